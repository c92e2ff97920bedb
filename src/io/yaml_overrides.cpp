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
  // yaml-cpp nodes are handles: `node = node[key]` would overwrite the node's contents, so the
  // walk rebinds with reset().
  YAML::Node node = root;
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + parts[i];
    if (!node[parts[i]]) node[parts[i]] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[parts[i]]);
    if (!node.IsMap()) throw std::invalid_argument(walked + " is not a mapping");
  }
  node[parts.back()] = value;
}

}  // namespace tss::io::detail
