description: Short scenarios for CI (under 2 minutes in all).
scenarios: [thesis_out_and_back, trolley_out_and_back]
