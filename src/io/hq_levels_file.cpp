// The Level boundaries file (hq_levels_file.hpp).
#include "tss/io/hq_levels_file.hpp"

#include <cmath>

#include "text_file.hpp"
#include "tss/io/model_file.hpp"
#include "yaml_fields.hpp"

namespace tss::io {

namespace {

// A value of `node` among `allowed`, or an error naming them.
std::string one_of(const detail::FieldReader& r, const YAML::Node& node, const std::string& field,
                   std::initializer_list<const char*> allowed) {
  const std::string value = node.IsScalar() ? node.Scalar() : "";
  std::string list;
  for (const char* a : allowed) {
    if (value == a) return value;
    list += std::string(list.empty() ? "" : ", ") + a;
  }
  r.fail(node, field + ": expected one of " + list + ", got '" + value + "'");
}

// A boundary line: [[x, y], ...], x non-decreasing; .inf allowed (no NaN).
std::optional<hq::BoundaryLine> read_line(const detail::FieldReader& r, const YAML::Node& node,
                                          const std::string& field) {
  if (node.IsNull()) return std::nullopt;
  if (!node.IsSequence() || node.size() < 2)
    r.fail(node, field + ": expected a list of at least two [x, y] points (or null: not known)");
  hq::BoundaryLine line;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node p = node[i];
    const std::string at = field + "[" + std::to_string(i) + "]";
    if (!p.IsSequence() || p.size() != 2) r.fail(p, at + ": expected a point [x, y]");
    std::array<double, 2> xy{};
    for (std::size_t k = 0; k < 2; ++k) {
      try {
        xy[k] = p[k].as<double>();
      } catch (const YAML::Exception&) {
        r.fail(p[k], at + ": expected a number, got '" + (p[k].IsScalar() ? p[k].Scalar() : "") + "'");
      }
      if (std::isnan(xy[k])) r.fail(p[k], at + ": must be a number (.inf allowed), not NaN");
    }
    if (!line.empty() && xy[0] < line.back()[0])
      r.fail(p, at + ": x must not decrease along the line");
    line.push_back(xy);
  }
  return line;
}

hq::LevelChart read_chart(const detail::FieldReader& r, const YAML::Node& node,
                          const std::string& field) {
  r.reject_unknown_keys(node, {"criterion", "axes", "mte_category", "better", "boundaries",
                               "mark", "source", "assumption"},
                        field);
  hq::LevelChart c;
  c.criterion = one_of(r, r.require(node, "criterion", field + ".criterion"),
                       field + ".criterion", {"attitude_bandwidth", "heave"});
  if (c.criterion == "attitude_bandwidth") {
    const YAML::Node axes = r.require(node, "axes", field + ".axes");
    if (!axes.IsSequence() || axes.size() == 0)
      r.fail(axes, field + ".axes: expected a list of roll, pitch, yaw");
    for (std::size_t i = 0; i < axes.size(); ++i)
      c.axes.push_back(one_of(r, axes[i], field + ".axes", {"roll", "pitch", "yaw"}));
    c.mte_category = one_of(r, r.require(node, "mte_category", field + ".mte_category"),
                            field + ".mte_category",
                            {"target_acquisition_and_tracking", "all_other_mtes"});
  } else {
    c.axes = {"heave"};
    c.mte_category = one_of(r, r.require(node, "mte_category", field + ".mte_category"),
                            field + ".mte_category", {"all"});
  }
  c.better = one_of(r, r.require(node, "better", field + ".better"), field + ".better",
                    {"right_below", "left_below"}) == "right_below"
                 ? hq::BetterSide::kRightBelow
                 : hq::BetterSide::kLeftBelow;
  const YAML::Node b = r.require(node, "boundaries", field + ".boundaries");
  r.reject_unknown_keys(b, {"level_1", "level_2"}, field + ".boundaries");
  c.level_1 = read_line(r, r.require(b, "level_1", field + ".boundaries.level_1"),
                        field + ".boundaries.level_1");
  c.level_2 = read_line(r, r.require(b, "level_2", field + ".boundaries.level_2"),
                        field + ".boundaries.level_2");
  c.mark = one_of(r, r.require(node, "mark", field + ".mark"), field + ".mark", {"H", "M", "L"});
  const YAML::Node source = r.require(node, "source", field + ".source");
  if (!source.IsScalar() || source.Scalar().empty())
    r.fail(source, field + ".source: expected where the numbers come from");
  c.source = source.Scalar();
  if (node["assumption"] && node["assumption"].IsScalar()) c.assumption = node["assumption"].Scalar();
  return c;
}

}  // namespace

LevelCharts parse_level_charts(const std::string& yaml_text, const std::string& file_label) {
  return detail::with_yaml_errors_located(file_label, [&] {
    const YAML::Node root = detail::load_document(yaml_text, file_label);
    const detail::FieldReader r{file_label};
    r.reject_unknown_keys(root, {"standard", "charts"}, "");
    LevelCharts out;
    out.path = file_label;
    if (root["standard"] && root["standard"].IsScalar()) out.standard = root["standard"].Scalar();
    const YAML::Node charts = r.require(root, "charts", "charts");
    if (!charts.IsSequence() || charts.size() == 0) r.fail(charts, "charts: expected a list");
    for (std::size_t i = 0; i < charts.size(); ++i)
      out.charts.push_back(read_chart(r, charts[i], "charts[" + std::to_string(i) + "]"));
    return out;
  });
}

LevelCharts load_level_charts(const std::string& path) {
  return parse_level_charts(read_text_file(path, "Level boundaries file"), path);
}

std::string default_level_charts_path() {
  return data_directory() + "/hq/ads33e_small_amplitude.yaml";
}

}  // namespace tss::io
