#pragma once
// The thesis's qualitative findings, declared next to the spec they rest on ("findings" in a
// spec) and checked against result tables. A finding holds when every one of its claims does:
//
//   {"id": "eq15_helps", "section": "3.3",
//    "claim": "the eq. 15 ankle reflex helps for B from 1/100000 to 1/1000",
//    "all": [{"longer": ["B = 1/1000", "B = 1/5000"], "than": "B = 0 (ankle reflex off)"}]}
//
// Claims (rows are referred to by label; {"table": id, "row": label} or {"table": id,
// "all": true} reach another table's rows):
//   {"walks_on": [rows], "share": s}   at least share s (default 1) of the rows walk on
//   {"falls": [rows], "share": s}      at least share s of the rows fall
//   {"longer": [rows], "than": row}    each row's value above the reference's (walk time: a row
//                                      that walks on counts as the trial length)
//   {"less": row, "than": row}         the row's value below the reference's
//   {"decreasing": [rows]}             values finite and strictly decreasing in the order given
//   {"negative": row, "field": f}      the median of the row's result field f below 0
//   {"power_law": {"along": name, "exponent": k, "tolerance": t, "max_se": e}}
//                                      this table's values ~ name^k: |k_fit - k| <= max(t, 2 se);
//                                      inconclusive when se > e
// A row's value is its table's measure (the median over its start phases).
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace walker {

struct ExperimentSpec;
using TablesById = std::map<std::string, nlohmann::ordered_json>;

struct Finding {
  std::string id;
  std::string spec;       // the spec that declares it
  std::string section;
  std::string claim;
  std::string verdict;    // "holds", "does not hold", "inconclusive", "not run"
  std::string evidence;   // our numbers
};

// Checks the structure of a spec's "findings" and that its own row labels exist; throws
// ConfigError naming the file and JSON path.
void validate_findings(const nlohmann::json& findings, const ExperimentSpec& spec, const std::string& file);

// The rows the findings of `specs` name in other tables ({"table": id, ...}): each such table
// must be one of `specs` (the tables of the run: a finding about a table that is not run would
// only ever say "not run") and hold the label. Throws ConfigError naming the file and finding.
void check_finding_tables(const std::vector<ExperimentSpec>& specs);

// Every finding of every spec, in spec order, against the tables by id.
std::vector<Finding> check_findings(const std::vector<ExperimentSpec>& specs, const TablesById& tables);

}  // namespace walker
