// Published trim curves from the configuration source file.
#include "tss/io/flight_test_file.hpp"

#include <yaml-cpp/yaml.h>

#include "text_file.hpp"
#include "yaml_fields.hpp"

namespace tss::io {

std::vector<analysis::TrimCurve> load_trim_flight_test(const std::string& path,
                                                       const std::string& helicopter) {
  const std::string text = read_text_file(path, "flight-test file");
  return detail::with_yaml_errors_located(path, [&] {
    const detail::FieldReader r{path};
    const YAML::Node root = detail::load_document(text, path);
    const std::string where = helicopter + ".trim_flight_test";
    const YAML::Node block =
        r.require(r.require(root, helicopter, helicopter), "trim_flight_test", where);
    std::vector<analysis::TrimCurve> curves;
    for (const char* q : {"Theta", "theta0", "theta1s", "theta1c", "theta0T", "power"}) {
      if (!block[q]) continue;
      analysis::TrimCurve c;
      c.quantity = q;
      c.unit = block[q]["kW"] ? "kW" : "deg";
      const std::string field = where + "." + q;
      const YAML::Node speeds = r.require(block[q], "V_kn", field + ".V_kn");
      const YAML::Node values = r.require(block[q], c.unit, field + "." + c.unit);
      if (!speeds.IsSequence() || !values.IsSequence() || speeds.size() != values.size())
        r.fail(block[q], field + ": V_kn and " + c.unit + " must be lists of one length");
      for (std::size_t i = 0; i < speeds.size(); ++i) {
        c.speed_kt.push_back(r.number(speeds[i], field + ".V_kn"));
        c.value.push_back(r.number(values[i], field + "." + c.unit));
      }
      curves.push_back(c);
    }
    if (curves.empty()) r.fail(block, where + ": no trim curves");
    return curves;
  });
}

}  // namespace tss::io
