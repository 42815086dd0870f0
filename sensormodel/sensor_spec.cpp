#include "sensormodel/sensor_spec.h"

#include "common/yaml_options.h"

namespace navbench::sensormodel {

void validate_sensors(const SensorSpec& s, const YAML::Node& root, const std::string& file) {
  for (std::size_t i = 0; i < s.gnss.outages.size(); ++i)
    if (s.gnss.outages[i].end_s <= s.gnss.outages[i].start_s)
      throw_yaml_error(file, root["gnss"]["outages"][i] ? root["gnss"]["outages"][i] : root, "gnss.outages",
                       "end_s must be after start_s");
}

}  // namespace navbench::sensormodel
