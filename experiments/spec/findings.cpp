#include "experiments/spec/findings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/config_reader.hpp"
#include "experiments/spec/experiment_spec.hpp"
#include "search/scaling_fit.hpp"
#include "core/math_constants.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

const std::vector<std::string> kClaims = {"walks_on", "falls", "longer", "less", "decreasing", "negative", "power_law"};

// --- Validation -------------------------------------------------------------------------

void check_ref(ConfigReader& where, const std::string& key, const nlohmann::json& ref, const ExperimentSpec& spec) {
  if (ref.is_string()) {
    const std::string label = ref.get<std::string>();
    for (const SpecRow& r : spec.rows)
      if (r.label == label) return;
    where.fail(key, "no row labelled '" + label + "' in this spec");
  }
  if (ref.is_object() && ref.contains("table") && ref["table"].is_string() &&
      ((ref.contains("row") && ref["row"].is_string() && ref.size() == 2) ||
       (ref.contains("all") && ref["all"] == true && ref.size() == 2)))
    return;
  where.fail(key, "a row is a label, {\"table\": id, \"row\": label} or {\"table\": id, \"all\": true}; got " +
                     describe_json_value(ref));
}

void check_refs(ConfigReader& where, const std::string& key, const ExperimentSpec& spec) {
  const nlohmann::json& v = where.node().at(key);
  if (!v.is_array() || v.empty()) where.fail(key, "expected a non-empty list of rows");
  for (const auto& ref : v) check_ref(where, key, ref, spec);
}

}  // namespace

void validate_findings(const nlohmann::json& findings, const ExperimentSpec& spec, const std::string& file) {
  if (!findings.is_array()) throw ConfigError(file, "findings", "expected a list");
  ConfigReader root(nlohmann::json{{"findings", findings}}, file);  // paths read findings[i]...
  for (ConfigReader f : root.children("findings")) {
    for (const char* k : {"id", "claim", "all"}) f.require(k);
    f.string("id", "");
    f.string("section", "");
    f.string("claim", "");
    if (!f.node().at("all").is_array() || f.node().at("all").empty()) f.fail("all", "expected a non-empty list of claims");
    for (ConfigReader c : f.children("all")) {
      std::string kind;
      for (const auto& name : kClaims)
        if (c.has(name)) kind = kind.empty() ? name : "two";
      if (kind.empty() || kind == "two")
        throw ConfigError(file, c.path(), "exactly one claim of: walks_on, falls, longer, less, decreasing, negative, power_law");
      if (kind == "walks_on" || kind == "falls" || kind == "decreasing") {
        check_refs(c, kind, spec);
        c.allow({kind});
        c.number("share", 1.0, 0.0, 1.0);
      } else if (kind == "longer") {
        check_refs(c, kind, spec);
        c.require("than");
        check_ref(c, "than", c.node().at("than"), spec);
        c.allow({kind, "than"});
      } else if (kind == "less") {
        c.require("than");
        check_ref(c, "less", c.node().at("less"), spec);
        check_ref(c, "than", c.node().at("than"), spec);
        c.allow({"less", "than"});
      } else if (kind == "negative") {
        check_ref(c, "negative", c.node().at("negative"), spec);
        c.allow({"negative"});
        c.string("field", "distance_m");
      } else {
        ConfigReader p = c.child("power_law");
        p.require("along");
        p.string("along", "");
        p.number("exponent", 0.5, -10, 10);
        p.number("tolerance", 0.1, 0, 10);
        p.number("max_se", 0.1, 0, 10);
      }
    }
  }
  root.finish();
}

namespace {

// --- Evaluation -------------------------------------------------------------------------

struct RowRef {
  const ojson* row = nullptr;  // nullptr: table not run
  std::string name;            // for the evidence
};

std::string finding_number(double v) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

std::string ours_text(const ojson& row) {
  const ojson& v = row["compare"]["ours"];
  if (v.is_string() && v.get<std::string>() == "inf") return "∞";
  if (v.is_number()) return finding_number(v.get<double>());
  return "–";
}

double value_of(const ojson& row) {
  const ojson& v = row["compare"]["ours"];
  if (v.is_string() && v.get<std::string>() == "inf") return row.value("trial_duration_s", kNaN);
  return v.is_number() ? v.get<double>() : kNaN;
}

bool walks_on(const ojson& row) { return row.value("status", "") == "walking"; }

class Evaluator {
 public:
  Evaluator(const ExperimentSpec& spec, const TablesById& tables) : spec_(spec), tables_(tables) {}

  // Resolves a reference to rows (several for {"all": true}); sets missing_ when a table is absent.
  std::vector<RowRef> resolve(const nlohmann::json& ref) {
    std::string table_id = spec_.id, label;
    bool all = false;
    if (ref.is_string()) label = ref.get<std::string>();
    else {
      table_id = ref["table"].get<std::string>();
      if (ref.contains("all")) all = true;
      else label = ref["row"].get<std::string>();
    }
    const auto it = tables_.find(table_id);
    if (it == tables_.end()) {
      missing_ = table_id;
      return {};
    }
    std::vector<RowRef> out;
    for (const auto& row : it->second["rows"]) {
      const std::string l = row.value("label", "");
      if (all || l == label) out.push_back({&row, (table_id == spec_.id ? "" : table_id + " ") + l});
    }
    if (out.empty()) {
      missing_ = table_id + " row '" + label + "'";
    }
    return out;
  }

  std::vector<RowRef> resolve_all(const nlohmann::json& refs) {
    std::vector<RowRef> out;
    for (const auto& r : refs)
      for (const RowRef& x : resolve(r)) out.push_back(x);
    return out;
  }

  // One claim: true/false, inconclusive (nullopt-like via flag), evidence appended.
  bool claim(const nlohmann::json& c, std::string& evidence, bool& inconclusive) {
    if (c.contains("walks_on") || c.contains("falls")) {
      const bool on = c.contains("walks_on");
      const std::vector<RowRef> rows = resolve_all(c[on ? "walks_on" : "falls"]);
      if (!missing_.empty()) return false;
      int n = 0;
      std::string list;
      for (const RowRef& r : rows) {
        n += walks_on(*r.row) == on ? 1 : 0;
        list += (list.empty() ? "" : ", ") + r.name + " " + ours_text(*r.row);
      }
      const double share = c.value("share", 1.0);
      evidence += std::string(on ? "walk on" : "fall") + " " + std::to_string(n) + "/" + std::to_string(rows.size()) +
                  (share < 1.0 ? " (needs " + finding_number(100 * share) + " %)" : "") + ": " + list;
      return n >= share * static_cast<double>(rows.size()) - 1e-9;
    }
    if (c.contains("longer")) {
      const std::vector<RowRef> rows = resolve_all(c["longer"]);
      const std::vector<RowRef> ref = resolve(c["than"]);
      if (!missing_.empty()) return false;
      const double base = value_of(*ref.at(0).row);
      int n = 0;
      std::string list;
      for (const RowRef& r : rows) {
        n += value_of(*r.row) > base ? 1 : 0;
        list += (list.empty() ? "" : ", ") + r.name + " " + ours_text(*r.row);
      }
      evidence += std::to_string(n) + "/" + std::to_string(rows.size()) + " above " + ref[0].name + " (" +
                  ours_text(*ref[0].row) + "): " + list;
      return n == static_cast<int>(rows.size());
    }
    if (c.contains("less")) {
      const std::vector<RowRef> a = resolve(c["less"]), b = resolve(c["than"]);
      if (!missing_.empty()) return false;
      const double va = value_of(*a[0].row), vb = value_of(*b[0].row);
      evidence += a[0].name + " " + ours_text(*a[0].row) + " vs " + b[0].name + " " + ours_text(*b[0].row) +
                  (std::isfinite(va / vb) ? " (ratio " + finding_number(va / vb) + ")" : "");
      return va < vb;
    }
    if (c.contains("decreasing")) {
      const std::vector<RowRef> rows = resolve_all(c["decreasing"]);
      if (!missing_.empty()) return false;
      bool ok = true;
      std::string list;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const double v = value_of(*rows[i].row);
        ok = ok && std::isfinite(v) && (i == 0 || v < value_of(*rows[i - 1].row));
        list += (list.empty() ? "" : ", ") + rows[i].name + " " + ours_text(*rows[i].row);
      }
      evidence += "in order: " + list;
      return ok;
    }
    if (c.contains("negative")) {
      const std::vector<RowRef> rows = resolve(c["negative"]);
      if (!missing_.empty()) return false;
      const std::string field = c.value("field", "distance_m");
      std::vector<double> v;
      for (const auto& rep : (*rows[0].row)["repeats"])
        if (rep.contains(field) && rep[field].is_number()) v.push_back(rep[field].get<double>());
      std::sort(v.begin(), v.end());
      const double med = v.empty() ? kNaN : v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      evidence += rows[0].name + ": " + field + " " + finding_number(med) + " (median), walk time " + ours_text(*rows[0].row);
      return med < 0;
    }
    // power_law over this table's rows.
    const nlohmann::json& p = c["power_law"];
    const std::vector<RowRef> rows = resolve(nlohmann::json{{"table", spec_.id}, {"all", true}});
    if (!missing_.empty()) return false;
    const std::string along = p["along"].get<std::string>();
    std::vector<double> x, y, tx, ty;
    for (const RowRef& r : rows) {
      const ojson& vals = (*r.row)["values"];
      const double xv = vals.contains(along) && vals[along].is_number() ? vals[along].get<double>() : kNaN;
      const double yv = value_of(*r.row);
      if (std::isfinite(xv) && std::isfinite(yv) && yv > 0) x.push_back(xv), y.push_back(yv);
      const ojson& t = (*r.row)["compare"]["thesis"];
      if (std::isfinite(xv) && t.is_number()) tx.push_back(xv), ty.push_back(t.get<double>());
    }
    if (x.size() < 3) {
      evidence += "fewer than 3 rows with a value";
      return false;
    }
    const PowerLawFit fit = fit_power_law(x, y);
    const double k = p.value("exponent", 0.5), tol = p.value("tolerance", 0.1), max_se = p.value("max_se", 0.1);
    evidence += "ours k = " + finding_number(fit.k) + " ± " + finding_number(fit.se_k) + " (R² " + finding_number(fit.r_squared_log) + ", " +
                std::to_string(x.size()) + " rows)";
    if (tx.size() >= 3) {
      const PowerLawFit t = fit_power_law(tx, ty);
      evidence += "; the thesis's own rows give k = " + finding_number(t.k) + " ± " + finding_number(t.se_k);
    }
    if (fit.se_k > max_se) {
      inconclusive = true;
      return false;
    }
    return std::abs(fit.k - k) <= std::max(tol, 2 * fit.se_k);
  }

  Finding evaluate(const nlohmann::json& f) {
    Finding out;
    out.id = f.value("id", "");
    out.spec = spec_.id;
    out.section = f.value("section", "");
    out.claim = f.value("claim", "");
    bool holds = true, inconclusive = false;
    for (const auto& c : f["all"]) {
      std::string ev;
      bool inc = false;
      const bool ok = claim(c, ev, inc);
      if (!missing_.empty()) {
        out.verdict = "not run";
        out.evidence = "no result for " + missing_;
        return out;
      }
      holds = holds && ok;
      inconclusive = inconclusive || inc;
      out.evidence += (out.evidence.empty() ? "" : "; ") + ev;
    }
    out.verdict = inconclusive ? "inconclusive" : holds ? "holds" : "does not hold";
    return out;
  }

 private:
  const ExperimentSpec& spec_;
  const TablesById& tables_;
  std::string missing_;
};

}  // namespace

namespace {

// Every {"table": id, ...} reference under a claim, with the claim's JSON path.
void collect_table_refs(const nlohmann::json& v, const std::string& path,
                        std::vector<std::pair<std::string, const nlohmann::json*>>& out) {
  if (v.is_object() && v.contains("table") && v["table"].is_string()) {
    out.emplace_back(path, &v);
    return;
  }
  if (v.is_array())
    for (std::size_t i = 0; i < v.size(); ++i) collect_table_refs(v[i], path + "[" + std::to_string(i) + "]", out);
  if (v.is_object() && !v.contains("power_law"))
    for (const auto& [k, x] : v.items()) collect_table_refs(x, path + "." + k, out);
}

}  // namespace

void check_finding_tables(const std::vector<ExperimentSpec>& specs) {
  for (const ExperimentSpec& s : specs)
    for (std::size_t f = 0; f < s.findings.size(); ++f) {
      const std::string at = "findings[" + std::to_string(f) + "].all";
      std::vector<std::pair<std::string, const nlohmann::json*>> refs;
      if (s.findings[f].contains("all")) collect_table_refs(s.findings[f]["all"], at, refs);
      for (const auto& [path, ref] : refs) {
        const std::string id = (*ref)["table"].get<std::string>();
        const auto other = std::find_if(specs.begin(), specs.end(), [&](const ExperimentSpec& o) { return o.id == id; });
        if (other == specs.end())
          throw ConfigError(s.path, path + ".table",
                            "no table '" + id + "' in this run" + (specs.size() == 1 ? " (a sweep runs only its own table)" : ""));
        if (!ref->contains("row")) continue;
        const std::string label = (*ref)["row"].get<std::string>();
        if (std::none_of(other->rows.begin(), other->rows.end(), [&](const SpecRow& r) { return r.label == label; }))
          throw ConfigError(s.path, path + ".row", "no row labelled '" + label + "' in table '" + id + "'");
      }
    }
}

std::vector<Finding> check_findings(const std::vector<ExperimentSpec>& specs, const TablesById& tables) {
  std::vector<Finding> out;
  for (const ExperimentSpec& s : specs)
    for (const auto& f : s.findings) {
      Evaluator e(s, tables);
      out.push_back(e.evaluate(f));
    }
  return out;
}

}  // namespace walker
