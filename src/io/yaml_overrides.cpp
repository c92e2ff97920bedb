#include "yaml_overrides.hpp"

#include <stdexcept>
#include <vector>

namespace tss::io::detail {

namespace {
std::vector<std::string> split_key(const std::string& dotted_key) {
  std::vector<std::string> parts;
  std::string part;
  for (char ch : dotted_key + ".") {
    if (ch != '.') {
      part += ch;
      continue;
    }
    if (part.empty()) throw std::invalid_argument("a key part is empty");
    parts.push_back(part);
    part.clear();
  }
  return parts;
}
}  // namespace

void set_dotted_key(YAML::Node root, const std::string& dotted_key, const std::string& value_yaml) {
  const std::vector<std::string> parts = split_key(dotted_key);
  YAML::Node value;
  try {
    value = YAML::Load(value_yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("the value is not YAML (" + e.msg + ")");
  }
  // Walk with explicit copies: yaml-cpp nodes are handles, and assigning one handle to another
  // (node = node[key]) would overwrite the first node's contents instead of moving on.
  std::vector<YAML::Node> path{root};
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node parent = path.back();
    walked += (walked.empty() ? "" : ".") + parts[i];
    if (!parent[parts[i]]) parent[parts[i]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node child = parent[parts[i]];
    if (!child.IsMap()) throw std::invalid_argument(walked + " is not a mapping");
    path.push_back(child);
  }
  path.back()[parts.back()] = value;
}

}  // namespace tss::io::detail
