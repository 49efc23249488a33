#include "experiments/studies/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "core/config_reader.hpp"
#include "core/number_format.hpp"
#include "experiments/studies/reproduction.hpp"
#include "search/optimizer.hpp"

namespace walker {

namespace {

using ojson = nlohmann::ordered_json;

bool walks_on_thesis(const ojson& compare) {
  return compare.contains("thesis") && compare["thesis"].is_string() && compare["thesis"].get<std::string>() == "inf";
}

// The rows of a group of tables that have a walks-on verdict of the thesis: (table id, row index).
std::vector<std::pair<std::string, std::size_t>> verdict_rows(const TablesById& tables, const std::vector<std::string>& ids) {
  std::vector<std::pair<std::string, std::size_t>> out;
  for (const auto& id : ids) {
    const auto it = tables.find(id);
    if (it == tables.end()) continue;
    const ojson& rows = it->second["rows"];
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (rows[i].contains("compare") && rows[i]["compare"].contains("agree_walks_on") && rows[i].contains("walks_on_share"))
        out.push_back({id, i});
  }
  return out;
}

double share_of(const TablesById& tables, const std::string& id, std::size_t row) {
  return tables.at(id)["rows"][row]["walks_on_share"].get<double>();
}

int verdict_of(const TablesById& tables, const std::string& id, std::size_t row) {
  return walks_on_thesis(tables.at(id)["rows"][row]["compare"]) ? 1 : 0;
}

double clip(double p, double floor) { return std::clamp(p, floor, 1.0 - floor); }

// Weighted quantile q of values (weights sum to 1).
double weighted_quantile(std::vector<std::pair<double, double>> vw, double q) {
  std::sort(vw.begin(), vw.end());
  double acc = 0.0;
  for (const auto& [v, w] : vw) {
    acc += w;
    if (acc >= q - 1e-12) return v;
  }
  return vw.back().first;
}

ojson score_json(const PredictionScore& s) { return {{"rows", s.rows}, {"brier", s.brier}, {"log_loss", s.log_loss}}; }

}  // namespace

EnsembleDesign read_ensemble_design(const std::string& path) {
  ConfigReader cfg = ConfigReader::from_file(path);
  EnsembleDesign d;
  d.path = path;
  d.source = cfg.node();
  cfg.string("id", "");
  cfg.string("about", "");
  cfg.string("stated", "");
  d.seed = static_cast<std::uint64_t>(cfg.integer("seed", 1, 0, 2147483647));
  d.members = static_cast<std::size_t>(cfg.integer("members", 16, 1, 1000));
  d.lhs_candidates = static_cast<std::size_t>(cfg.integer("lhs_candidates", 16, 1, 1000));
  d.repeats = cfg.integer("repeats", 3, 1, 64);
  cfg.require("parameters");
  for (ConfigReader p : cfg.children("parameters")) {
    UncertainParameter u;
    p.require("name");
    u.name = p.string("name", "");
    const Setting* s = trial_registry()->find(u.name);
    if (!s) p.fail("name", "'" + u.name + "' is not a setting");
    if (s->kind != SettingKind::number) p.fail("name", "'" + u.name + "' is not a number setting");
    for (const auto& q : d.parameters)
      if (q.name == u.name) p.fail("name", "'" + u.name + "' is given twice");
    u.why = p.string("why", "");
    if (p.has("values")) {
      u.values = p.numbers("values", {}, s->min_value, s->max_value);
      if (u.values.empty()) p.fail("values", "an empty list");
      for (double v : u.values)
        if (s->integer && v != std::floor(v)) p.fail("values", shortest_text(v) + " is not whole (" + u.name + " is)");
    } else {
      p.require("lower");
      p.require("upper");
      u.lower = p.number("lower", 0.0, s->min_value, s->max_value);
      u.upper = p.number("upper", 0.0, s->min_value, s->max_value);
      u.log = p.string("scale", "linear", {"linear", "log"}) == "log";
      if (!(u.lower < u.upper)) p.fail("upper", "must be above lower");
      if (u.log && !(u.lower > 0.0)) p.fail("lower", "a log range needs lower > 0");
      if (s->integer) p.fail("name", "'" + u.name + "' is whole: give its \"values\"");
    }
    d.parameters.push_back(std::move(u));
  }
  if (d.parameters.empty()) cfg.fail("parameters", "no parameter");
  ConfigReader w = cfg.child("weighting");
  w.require("text");
  d.weighting_text = w.string("text", "");
  d.floor = w.number("floor", 0.05, 1e-6, 0.49);
  d.calibration = w.strings("calibration");
  d.heldout = w.strings("heldout");
  for (const auto& id : d.calibration)
    if (std::find(d.heldout.begin(), d.heldout.end(), id) != d.heldout.end())
      w.fail("heldout", "'" + id + "' is also a calibration table");
  cfg.finish();
  return d;
}

TrialSetup EnsembleMember::model(const TrialSetup& base) const {
  TrialSetup s = base;
  for (const auto& [name, v] : values) s.set(name, v);
  return s;
}

std::string EnsembleMember::options() const {
  std::string out;
  for (const auto& [name, v] : values) out += (out.empty() ? "--" : " --") + name + " " + shortest_text(v);
  return out;
}

ojson EnsembleMember::to_json() const {
  ojson v = ojson::object();
  for (const auto& [name, x] : values) v[name] = x;
  return {{"id", id}, {"settings", v}, {"options", options()}};
}

std::vector<EnsembleMember> draw_members(const EnsembleDesign& design, std::size_t n) {
  const auto unit = latin_hypercube(n, design.parameters.size(), design.lhs_candidates, design.seed);
  std::vector<EnsembleMember> out;
  for (std::size_t k = 0; k < n; ++k) {
    EnsembleMember m;
    m.id = (k < 10 ? "e0" : "e") + std::to_string(k);
    for (std::size_t j = 0; j < design.parameters.size(); ++j) {
      const UncertainParameter& p = design.parameters[j];
      const double u = unit[k][j];
      double v;
      if (!p.values.empty()) {
        const std::size_t i = std::min(p.values.size() - 1, static_cast<std::size_t>(u * static_cast<double>(p.values.size())));
        v = p.values[i];
      } else if (p.log) {
        v = std::exp(std::log(p.lower) + u * (std::log(p.upper) - std::log(p.lower)));
      } else {
        v = p.lower + u * (p.upper - p.lower);
      }
      if (p.values.empty()) v = std::clamp(v, p.lower, p.upper);  // exp(log) may round past an end
      m.values.push_back({p.name, v});
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::pair<double, double> wilson_interval_90(double p, std::size_t n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.6448536269514722, nn = static_cast<double>(n);
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(std::max(0.0, p * (1.0 - p) / nn + z * z / (4.0 * nn * nn))) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::map<std::string, std::vector<EnsembleRow>> ensemble_rows(const std::vector<TablesById>& member_tables) {
  std::map<std::string, std::vector<EnsembleRow>> out;
  if (member_tables.empty()) return out;
  for (const auto& [id, table] : member_tables.front()) {
    std::vector<EnsembleRow> rows(table["rows"].size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      EnsembleRow& r = rows[i];
      for (const TablesById& t : member_tables) {
        const ojson& row = t.at(id)["rows"][i];
        if (row.contains("walks_on_share") && row["walks_on_share"].is_number()) r.shares.push_back(row["walks_on_share"].get<double>());
      }
      if (r.shares.size() != member_tables.size()) {
        r.shares.clear();  // a row without a walks-on share (stand, best frequency)
        continue;
      }
      r.probability = std::accumulate(r.shares.begin(), r.shares.end(), 0.0) / static_cast<double>(r.shares.size());
      std::tie(r.lower, r.upper) = wilson_interval_90(r.probability, r.shares.size());
    }
    out[id] = std::move(rows);
  }
  return out;
}

EnsembleWeights calibration_weights(const std::vector<TablesById>& member_tables, const EnsembleDesign& design) {
  EnsembleWeights w;
  if (member_tables.empty()) return w;
  const auto rows = verdict_rows(member_tables.front(), design.calibration);
  w.calibration_rows = static_cast<int>(rows.size());
  int walks = 0;
  for (const auto& [id, i] : rows) walks += verdict_of(member_tables.front(), id, i);
  w.base_rate = rows.empty() ? 0.0 : static_cast<double>(walks) / static_cast<double>(rows.size());
  for (const TablesById& t : member_tables) {
    double ll = 0.0;
    for (const auto& [id, i] : rows) {
      const double p = clip(share_of(t, id, i), design.floor);
      ll += verdict_of(t, id, i) ? std::log(p) : std::log(1.0 - p);
    }
    w.log_likelihood.push_back(ll);
  }
  const double top = *std::max_element(w.log_likelihood.begin(), w.log_likelihood.end());
  double sum = 0.0;
  for (double ll : w.log_likelihood) sum += std::exp(ll - top);
  for (double ll : w.log_likelihood) w.weight.push_back(std::exp(ll - top) / sum);
  return w;
}

PredictionScore score_predictions(const std::vector<double>& p, const std::vector<int>& y, double floor) {
  PredictionScore s;
  s.rows = static_cast<int>(p.size());
  if (p.empty()) return s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.brier += (p[i] - y[i]) * (p[i] - y[i]);
    const double q = clip(p[i], floor);
    s.log_loss -= y[i] ? std::log(q) : std::log(1.0 - q);
  }
  s.brier /= static_cast<double>(p.size());
  s.log_loss /= static_cast<double>(p.size());
  return s;
}

EnsembleRunOutput run_ensemble(const std::vector<ExperimentSpec>& specs, const nlohmann::json& thesis_tables,
                               std::shared_ptr<const LearnedGait> gait, const TableRunOptions& options,
                               const std::vector<EnsembleMember>& members, const std::string& work_dir) {
  EnsembleRunOutput out;
  out.members = members;
  std::filesystem::create_directories(work_dir);
  for (const EnsembleMember& m : members) {
    TableRunOptions o = options;
    o.model = m.model(options.model);
    o.checkpoint_path = work_dir + "/" + m.id + ".checkpoint.jsonl";
    o.progress_label = "ensemble " + m.id;
    o.keep_checkpoints = true;  // until the whole ensemble has run (the caller removes work_dir)
    const TableRunOutput r = run_tables(specs, thesis_tables, gait, o);
    TablesById tables;
    for (std::size_t i = 0; i < specs.size(); ++i) tables[specs[i].id] = r.tables[i];
    out.member_tables.push_back(std::move(tables));
    out.evaluated += r.evaluated;
    out.resumed += r.resumed;
    out.wall_time_s += r.wall_time_s;
  }
  return out;
}

ojson ensemble_json(const EnsembleDesign& design, const EnsembleRunOutput& run, const std::vector<ExperimentSpec>& all_specs,
                    const TablesById& default_tables) {
  ojson out;
  out["design"] = design.source;
  out["trials"] = run.evaluated;
  out["resumed"] = run.resumed;
  out["wall_time_s"] = run.wall_time_s;
  ojson members = ojson::array();
  for (const EnsembleMember& m : run.members) members.push_back(m.to_json());
  out["members"] = members;
  // Rows.
  const auto rows = ensemble_rows(run.member_tables);
  ojson tables = ojson::object();
  for (const auto& [id, rs] : rows) {
    ojson t = ojson::array();
    const ojson& src = run.member_tables.front().at(id)["rows"];
    for (std::size_t i = 0; i < rs.size(); ++i) {
      if (rs[i].shares.empty()) continue;
      ojson r;
      r["row"] = i;
      r["label"] = src[i].value("label", "");
      if (src[i].contains("compare") && src[i]["compare"].contains("thesis")) r["thesis"] = src[i]["compare"]["thesis"];
      r["walks_on_probability"] = rs[i].probability;
      r["interval_90"] = {rs[i].lower, rs[i].upper};
      r["members_walk_on"] = rs[i].shares;
      t.push_back(r);
    }
    tables[id] = t;
  }
  out["tables"] = tables;
  // Findings over the members.
  std::map<std::string, std::pair<int, int>> held;  // id -> (holds, run)
  std::vector<Finding> order;
  for (const TablesById& t : run.member_tables) {
    const std::vector<Finding> f = check_findings(all_specs, t);
    if (order.empty()) order = f;
    for (const Finding& x : f) {
      if (x.verdict == "not run") continue;
      held[x.id].second += 1;
      held[x.id].first += x.verdict == "holds" ? 1 : 0;
    }
  }
  ojson findings = ojson::array();
  for (const Finding& f : order) {
    const auto it = held.find(f.id);
    if (it == held.end()) continue;
    findings.push_back({{"id", f.id}, {"spec", f.spec}, {"claim", f.claim}, {"members_run", it->second.second},
                        {"members_holding", it->second.first},
                        {"share_holding", static_cast<double>(it->second.first) / it->second.second}});
  }
  out["findings"] = findings;
  // Weighting and scores, where the calibration and held-out tables ran.
  const auto held_rows = verdict_rows(run.member_tables.front(), design.heldout);
  const auto cal_rows = verdict_rows(run.member_tables.front(), design.calibration);
  if (!held_rows.empty() && !cal_rows.empty()) {
    const EnsembleWeights w = calibration_weights(run.member_tables, design);
    ojson weighting;
    weighting["text"] = design.weighting_text;
    weighting["floor"] = design.floor;
    weighting["calibration_rows"] = w.calibration_rows;
    weighting["log_likelihood"] = w.log_likelihood;
    weighting["weight"] = w.weight;
    double sq = 0.0;
    for (double x : w.weight) sq += x * x;
    weighting["effective_members"] = 1.0 / sq;
    out["weighting"] = weighting;
    std::vector<double> pw, pu, pd, pb;
    std::vector<int> y;
    ojson per_row = ojson::array();
    for (const auto& [id, i] : held_rows) {
      double weighted = 0.0, unweighted = 0.0;
      for (std::size_t m = 0; m < run.member_tables.size(); ++m) {
        const double s = share_of(run.member_tables[m], id, i);
        weighted += w.weight[m] * s;
        unweighted += s / static_cast<double>(run.member_tables.size());
      }
      const bool has_default = default_tables.count(id) && default_tables.at(id)["rows"][i].contains("walks_on_share");
      const double deflt = has_default ? share_of(default_tables, id, i) : w.base_rate;
      pw.push_back(weighted);
      pu.push_back(unweighted);
      pd.push_back(deflt);
      pb.push_back(w.base_rate);
      y.push_back(verdict_of(run.member_tables.front(), id, i));
      per_row.push_back({{"table", id}, {"row", i}, {"label", run.member_tables.front().at(id)["rows"][i].value("label", "")},
                         {"thesis_walks_on", y.back() == 1}, {"weighted", weighted}, {"unweighted", unweighted},
                         {"default", deflt}});
    }
    ojson scores;
    scores["weighted_ensemble"] = score_json(score_predictions(pw, y, design.floor));
    scores["unweighted_ensemble"] = score_json(score_predictions(pu, y, design.floor));
    scores["default_model"] = score_json(score_predictions(pd, y, design.floor));
    scores["base_rate"] = score_json(score_predictions(pb, y, design.floor));
    scores["base_rate_value"] = w.base_rate;
    out["heldout_scores"] = scores;
    out["heldout_rows"] = per_row;
    // The posterior of each parameter against its prior (the members' own spread).
    ojson posterior = ojson::array();
    for (std::size_t j = 0; j < design.parameters.size(); ++j) {
      std::vector<std::pair<double, double>> post, prior;
      double mean = 0.0;
      for (std::size_t m = 0; m < run.members.size(); ++m) {
        const double v = run.members[m].values[j].second;
        post.push_back({v, w.weight[m]});
        prior.push_back({v, 1.0 / static_cast<double>(run.members.size())});
        mean += w.weight[m] * v;
      }
      posterior.push_back({{"name", design.parameters[j].name},
                           {"posterior_mean", mean},
                           {"posterior_q05_q50_q95", {weighted_quantile(post, 0.05), weighted_quantile(post, 0.5), weighted_quantile(post, 0.95)}},
                           {"prior_q05_q50_q95", {weighted_quantile(prior, 0.05), weighted_quantile(prior, 0.5), weighted_quantile(prior, 0.95)}}});
    }
    out["posterior"] = posterior;
    // The most likely members, for the searches that tune gains per robot.
    std::vector<std::size_t> idx(run.members.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return w.weight[a] > w.weight[b]; });
    ojson likely = ojson::array();
    for (std::size_t k = 0; k < std::min<std::size_t>(3, idx.size()); ++k) likely.push_back(run.members[idx[k]].id);
    out["most_likely_members"] = likely;
  }
  return out;
}

void annotate_table_with_ensemble(ojson& table, const std::vector<EnsembleRow>& rows, const std::vector<EnsembleMember>& members) {
  for (std::size_t i = 0; i < rows.size() && i < table["rows"].size(); ++i) {
    if (rows[i].shares.empty()) continue;
    ojson per = ojson::object();
    for (std::size_t m = 0; m < members.size() && m < rows[i].shares.size(); ++m) per[members[m].id] = rows[i].shares[m];
    table["rows"][i]["ensemble"] = {{"walks_on_probability", rows[i].probability},
                                    {"interval_90", {rows[i].lower, rows[i].upper}},
                                    {"members_walk_on", per}};
  }
}

}  // namespace walker
