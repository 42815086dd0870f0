#pragma once
// Any program can be scored: it is run as `sh -c COMMAND` with {in} replaced by a copy of
// the recording folder and {out} by the folder it must write estimate.csv or estimate.tum
// (and optionally estimate.json) into. Both sit in a scratch folder of their own, which is
// also its working directory, so nothing the program is given leads to the answer folder
// or to other runs; its outputs are then moved into the run's folder. (This keeps honest
// programs honest: it is no sandbox against one that searches the disk.) It gets a time limit (its whole process group is killed when it runs
// over), its stdout and stderr go to {out}/stderr.log, and a failure, a time-out or a
// malformed track is reported as an error that names the cause.
#include <filesystem>
#include <string>

namespace navbench::bench {

struct ExternalEstimator {
  std::string name = "external";  // name on the scoreboard
  std::string command;            // e.g. "python3 my_estimator.py {in} {out}"
  double timeout_s = 300.0;       // wall-time limit (s)
};

// Runs it; throws std::runtime_error with the reason when it fails or writes no valid track.
void run_external_estimator(const ExternalEstimator& estimator, const std::filesystem::path& recording_dir,
                            const std::filesystem::path& out_dir);

}  // namespace navbench::bench
