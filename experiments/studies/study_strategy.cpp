#include "experiments/studies/study_strategy.hpp"

#include "core/config_reader.hpp"

namespace walker {

std::string to_string(StudyStrategy s) { return s == StudyStrategy::full ? "full" : "fast"; }

StudyStrategy study_strategy_from_string(const std::string& s) {
  if (s == "full") return StudyStrategy::full;
  if (s == "fast") return StudyStrategy::fast;
  throw ConfigError("--strategy", "", "unknown strategy '" + s + "' (expected full or fast)");
}

}  // namespace walker
