#include "search/shard.hpp"

#include <regex>
#include <stdexcept>

namespace walker {

Shard parse_shard(const std::string& text) {
  static const std::regex form("([0-9]{1,6})/([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, form)) throw std::invalid_argument("expected K/N (e.g. 2/8), got '" + text + "'");
  Shard s;
  s.index = std::stoi(m[1]);
  s.count = std::stoi(m[2]);
  if (s.count < 1 || s.count > 100000) throw std::invalid_argument("N must be 1..100000 in '" + text + "'");
  if (s.index < 1 || s.index > s.count) throw std::invalid_argument("K must be 1..N in '" + text + "'");
  return s;
}

bool in_shard(std::size_t row_index, const Shard& shard) {
  return !shard.active() || row_index % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index - 1);
}

std::string shard_checkpoint_path(const std::string& path, const Shard& shard) {
  const std::string suffix = ".jsonl";
  const std::string tag = ".shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
  if (path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0)
    return path.substr(0, path.size() - suffix.size()) + tag + suffix;
  return path + tag;
}

std::string unsharded_checkpoint_name(const std::string& name) {
  static const std::regex tag("(.*)\\.shard-[0-9]+-of-[0-9]+(\\.jsonl)?");
  std::smatch m;
  if (!std::regex_match(name, m, tag)) return "";
  return m[1].str() + m[2].str();
}

}  // namespace walker
