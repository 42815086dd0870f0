#pragma once
// The navbench subcommands. Each add_* registers one subcommand; when it is the one given,
// its callback stores the work to do in `action` (run after parsing succeeded).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "common/frames.h"

namespace navbench::cli {

using Action = std::function<int()>;

void add_simulate(CLI::App& app, Action& action);
void add_estimate(CLI::App& app, Action& action);
void add_score(CLI::App& app, Action& action);
void add_run(CLI::App& app, Action& action);
void add_merge(CLI::App& app, Action& action);
void add_list(CLI::App& app, Action& action);
void add_interpolate(CLI::App& app, Action& action);
void add_convert_wmm(CLI::App& app, Action& action);
void add_plot(CLI::App& app, Action& action);
void add_calibrate(CLI::App& app, Action& action);
void add_study(CLI::App& app, Action& action);
void add_disturbance_study(CLI::App& study_command, Action& action);  // under `study`
void add_allan(CLI::App& app, Action& action);
void add_import(CLI::App& app, Action& action);
void add_compare(CLI::App& app, Action& action);
void add_realism(CLI::App& app, Action& action);

// "X,Y,Z" -> vector; throws CLI::ValidationError naming the option.
Vec3 parse_vec3(const std::string& text, const std::string& option);
std::vector<std::string> split_list(const std::string& text);
// "LAT,LON" in degrees, both numbers parsed whole and in range; throws CLI::ValidationError
// naming --move-to.
std::pair<double, double> parse_lat_lon(const std::string& text);

// A seed is a whole number 0 .. 2^64 - 1 written in digits: "-1" (which an unsigned parse
// wraps to 2^64 - 1) and "3x" are refused with the option's name.
const CLI::Validator& seed_validator();
// Finite numbers > 0 and >= 0, the whole text parsed ("nan", "inf" and "3x" refused).
const CLI::Validator& positive_number();
const CLI::Validator& non_negative_number();

}  // namespace navbench::cli
