#include "experiments/studies/scaling_laws.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/svg_plot.hpp"
#include "core/output_folder.hpp"
#include "experiments/studies/progress.hpp"
#include "experiments/studies/speed_chains.hpp"
#include "experiments/studies/table_runner.hpp"
#include "search/parallel_evaluate.hpp"
#include "search/result_table.hpp"
#include "core/math_constants.hpp"

namespace walker {

const char* const kScalingGains[3] = {"B_ankle", "B_knee", "B_ankle_bis"};
const char* const kScalingSpace = kThreeGainSpace;

// Labelled as the thesis's wherever it is written.
double thesis_scaling_gain(const std::string& g, double x) {
  if (g == "B_ankle") return 0.1 * x * x * x;
  if (g == "B_ankle_bis") return 0.1 * x * x;
  return std::pow(500.0, 1.0 / (x * x));
}
const char* thesis_scaling_formula(const std::string& g) {
  if (g == "B_ankle") return "0.1 x^3";
  if (g == "B_ankle_bis") return "0.1 x^2";
  return "500^(1/x^2)";
}

ScalingLawsSettings quick_scaling_laws_settings() {
  ScalingLawsSettings st;
  st.quick = true;
  st.budget = 6;
  st.seeds = 2;
  st.finalists = 1;
  st.speed_min = 1.0, st.speed_max = 1.1, st.speed_step = 0.1, st.speed_cap = 1.1;
  st.heldout = {1.05};
  st.search_duration_s = 3.0, st.final_duration_s = 4.0;
  st.check_phases = {0.5, 2.5};
  st.search_phases = {0.0};
  return st;
}

namespace {


double round6(double v) { return std::round(v * 1e6) / 1e6; }

// Fast: half the evaluations per optimisation (most start from the neighbour's optimum).
std::size_t fast_budget(const ScalingLawsSettings& st) { return std::max<std::size_t>(1, st.budget / 2); }

TrialSetup base_setup(const ScalingLawsSettings& st) {
  TrialSetup s = st.model;
  for (const char* reflex : {"ankle", "knee", "sagittal"}) s.set(reflex, 1.0);  // eq. 17, eq. 20, eq. 25: the defaults
  return s;
}

GainSearchSpec make_spec(const ScalingLawsSettings& st, double speed, std::uint64_t seed) {
  GainSearchSpec spec;
  spec.base = base_setup(st);
  spec.base.set("speed", speed);
  spec.conditions = condition_product({{"start_phase_rad", st.search_phases}});
  spec.space = parse_search_space(kScalingSpace);
  spec.search_duration_s = st.search_duration_s;
  spec.final_duration_s = st.final_duration_s;
  spec.finalists = st.finalists;
  spec.check_phases_rad = st.check_phases;
  spec.optimizer.budget = st.budget;
  spec.optimizer.seed = seed;
  spec.optimizer.threads = 1;  // one job per thread: the jobs run side by side
  return spec;
}

// Runs the jobs side by side, one optimisation per thread (results do not depend on it).
void run_jobs(std::vector<ScalingRun>& runs, std::size_t first, const ScalingLawsSettings& st, const TrialContext& ctx,
              Progress* progress) {
  std::exception_ptr failure;
  const int n = resolve_thread_count(st.threads);
#pragma omp parallel for schedule(dynamic, 1) num_threads(n)
  for (std::ptrdiff_t i = static_cast<std::ptrdiff_t>(first); i < static_cast<std::ptrdiff_t>(runs.size()); ++i) {
    try {
      ScalingRun& r = runs[static_cast<std::size_t>(i)];
      GainSearchSpec spec = make_spec(st, r.speed, r.seed);
      if (progress) spec.optimizer.on_evaluation = [progress](const HistoryEntry&) { progress->tick(); };
      r.outcome = run_gain_search(spec, ctx);
      r.enters_fit = !r.heldout && r.outcome.final_walks;
    } catch (...) {
#pragma omp critical(walker_scaling_jobs)
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

// Fixed gains (a law's prediction, the thesis scheme) run like an optimum's winner: final
// trials at the search phases, then the check phases.
struct FixedGains {
  std::string label;
  double speed = 0.0;
  ParamRow gains;  // B_ankle, B_knee, B_ankle_bis
  std::size_t first = 0;  // into the flat trial list
};

struct FixedStats {
  std::vector<TrialResult> finals, checks;
  std::vector<double> final_scores, check_scores;
  bool final_walks = true;
  double check_share = 0.0, check_mean_score = 0.0, final_mean_score = 0.0;
};

std::vector<TrialSetup> fixed_setups(const FixedGains& f, const ScalingLawsSettings& st) {
  std::vector<TrialSetup> out;
  TrialSetup s = base_setup(st);
  s.set("speed", f.speed);
  s.set("duration_s", st.final_duration_s);
  s = setup_with(s, f.gains);
  for (double ph : st.search_phases) {
    out.push_back(s);
    out.back().set("start_phase_rad", ph);
  }
  for (double ph : st.check_phases) {
    out.push_back(s);
    out.back().set("start_phase_rad", ph);
  }
  return out;
}

FixedStats fixed_stats(const std::vector<TrialSetup>& setups, const std::vector<TrialResult>& all, std::size_t first,
                       const ScalingLawsSettings& st) {
  FixedStats s;
  const ScoreSettings score;
  std::size_t walks = 0;
  for (std::size_t i = 0; i < st.search_phases.size() + st.check_phases.size(); ++i) {
    const TrialResult& r = all[first + i];
    const double sc = gain_score(r, setups[first + i].condition(), score);
    if (i < st.search_phases.size()) {
      s.finals.push_back(r);
      s.final_scores.push_back(sc);
      s.final_walks = s.final_walks && r.status == TrialStatus::walking;
      s.final_mean_score += sc / static_cast<double>(st.search_phases.size());
    } else {
      s.checks.push_back(r);
      s.check_scores.push_back(sc);
      walks += r.status == TrialStatus::walking;
      s.check_mean_score += sc / static_cast<double>(st.check_phases.size());
    }
  }
  s.check_share = st.check_phases.empty() ? 0.0 : static_cast<double>(walks) / static_cast<double>(st.check_phases.size());
  return s;
}

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? kNaN : s / static_cast<double>(v.size());
}

nlohmann::ordered_json stats_json(const FixedStats& s, const ParamRow& gains) {
  nlohmann::ordered_json j;
  j["gains"] = gains.to_json();
  j["final_walks"] = s.final_walks;
  nlohmann::ordered_json wt = nlohmann::ordered_json::array();
  for (const TrialResult& r : s.finals) wt.push_back(r.walk_time_s);
  j["final_walk_time_s"] = wt;
  put_number(j, "final_mean_score", s.final_mean_score);
  nlohmann::ordered_json cw = nlohmann::ordered_json::array();
  for (const TrialResult& r : s.checks) cw.push_back(r.walk_time_s);
  j["check_walk_time_s"] = cw;
  j["check_walk_share"] = s.check_share;
  put_number(j, "check_mean_score", s.check_mean_score);
  return j;
}

// The outcome of an optimum in the same terms as FixedStats.
FixedStats outcome_stats(const GainSearchOutcome& o) {
  FixedStats s;
  for (const ConditionOutcome& c : o.per_condition) {
    s.finals.push_back(c.final_trial);
    s.final_scores.push_back(c.final_score);
    s.final_walks = s.final_walks && c.final_trial.status == TrialStatus::walking;
    for (std::size_t p = 0; p < c.phase_trials.size(); ++p) {
      s.checks.push_back(c.phase_trials[p]);
      s.check_scores.push_back(c.phase_scores[p]);
    }
  }
  s.final_mean_score = mean_of(s.final_scores);
  s.check_mean_score = mean_of(s.check_scores);
  s.check_share = o.phase_walk_share();
  return s;
}

nlohmann::ordered_json power_json(const PowerLawFit& f) {
  nlohmann::ordered_json j;
  put_number(j, "a", f.a);
  put_number(j, "k", f.k);
  put_number(j, "se_a", f.se_a);
  put_number(j, "se_k", f.se_k);
  put_number(j, "r_squared_log", f.r_squared_log);
  put_number(j, "r_squared", f.check.r_squared);
  j["n"] = f.n;
  return j;
}

std::size_t distinct(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  return static_cast<std::size_t>(std::unique(x.begin(), x.end()) - x.begin());
}

// Per gain: the pooled power law, per-seed power laws and their spread, the thesis's form
// fitted (c x^2, c x^3, base^(1/x^2)), and the thesis's scheme itself against our points.

nlohmann::ordered_json fit_gain(const std::string& g, const std::vector<ScalingRun>& runs, const ScalingLawsSettings& st, ScalingGainFit& out,
                                double* form_param) {
  nlohmann::ordered_json j;
  std::vector<double> x, y;
  for (const ScalingRun& r : runs)
    if (!r.heldout && r.enters_fit) {
      x.push_back(r.speed);
      y.push_back(r.outcome.best.at(g));
    }
  j["points"] = x.size();
  j["distinct_speeds"] = distinct(x);
  if (x.empty()) {
    j["note"] = "no optimum walks: nothing to fit";
    return j;
  }
  j["speed_range"] = {*std::min_element(x.begin(), x.end()), *std::max_element(x.begin(), x.end())};
  try {
    out.pooled = fit_power_law(x, y);
    out.ok = true;
    j["power_law"] = power_json(out.pooled);
  } catch (const std::invalid_argument& e) {
    j["power_law"] = {{"error", e.what()}};
  }
  std::vector<PowerLawFit> per;
  nlohmann::ordered_json per_seed = nlohmann::ordered_json::array();
  for (std::size_t s = 0; s < st.seeds; ++s) {
    std::vector<double> xs, ys;
    for (const ScalingRun& r : runs)
      if (!r.heldout && r.enters_fit && r.seed == st.first_seed + s) {
        xs.push_back(r.speed);
        ys.push_back(r.outcome.best.at(g));
      }
    nlohmann::ordered_json e;
    e["seed"] = st.first_seed + s;
    e["points"] = xs.size();
    if (distinct(xs) >= 2) {
      per.push_back(fit_power_law(xs, ys));
      e["power_law"] = power_json(per.back());
    }
    per_seed.push_back(e);
  }
  j["per_seed"] = per_seed;
  nlohmann::ordered_json spread;
  if (!per.empty()) {
    const ExponentSpread sp = exponent_spread(per);
    put_number(spread, "mean_k", sp.mean_k);
    put_number(spread, "std_k", sp.std_k);
    spread["n"] = sp.n;
  } else {
    spread["note"] = "no seed has optima at 2 or more speeds";
  }
  j["seed_spread"] = spread;

  nlohmann::ordered_json form;
  try {
    if (g == "B_knee") {
      const InverseSquareBaseFit f = fit_inverse_square_base(x, y);
      form["form"] = "base^(1/x^2)";
      put_number(form, "base", f.base);
      put_number(form, "se_ln_base", f.se_ln_base);
      put_number(form, "r_squared", f.check.r_squared);
      form["thesis_base"] = 500.0;
      *form_param = f.base;
    } else {
      const double k = g == "B_ankle" ? 3.0 : 2.0;
      const FixedExponentFit f = fit_fixed_exponent(x, y, k);
      form["form"] = g == "B_ankle" ? "c x^3" : "c x^2";
      put_number(form, "c", f.scale);
      put_number(form, "r_squared", f.check.r_squared);
      form["thesis_c"] = 0.1;
      *form_param = f.scale;
    }
  } catch (const std::invalid_argument& e) {
    form["error"] = e.what();
  }
  j["thesis_form_fit"] = form;

  nlohmann::ordered_json th;
  th["formula"] = thesis_scaling_formula(g);
  std::vector<double> pred;
  double log_ratio = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    pred.push_back(thesis_scaling_gain(g, x[i]));
    log_ratio += std::log(y[i] / pred.back()) / static_cast<double>(x.size());
  }
  put_number(th, "r_squared_vs_ours", check_model(y, pred).r_squared);
  put_number(th, "geometric_mean_ratio_ours_to_thesis", std::exp(log_ratio));
  // The thesis law's own power-law exponent over the same speed range (2 and 3 exactly for
  // the ankle gains; the knee law is not a power law, this is its best local equivalent).
  const double lo = *std::min_element(x.begin(), x.end()), hi = *std::max_element(x.begin(), x.end());
  if (hi > lo) {
    std::vector<double> tx, ty;
    for (int i = 0; i <= 20; ++i) {
      tx.push_back(lo + (hi - lo) * i / 20.0);
      ty.push_back(thesis_scaling_gain(g, tx.back()));
    }
    put_number(th, "power_law_k_equivalent", fit_power_law(tx, ty).k);
  }
  j["thesis_scheme"] = th;
  return j;
}

// --- The figure: log10 gain against speed, points per seed, fits, thesis curves. ------
const char* const kSeedColors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};

void add_marker(PlotSpec& p, double x, double y, const std::string& color, const std::string& label, double half_w) {
  PlotSeries s;
  s.label = label;
  s.color = color;
  s.width_px = 6.0;
  s.x = {x - half_w, x + half_w};
  s.y = {y, y};
  p.series.push_back(s);
}

std::string render_figure(const std::vector<ScalingRun>& runs, const ScalingLawsSettings& st,
                          const std::array<ScalingGainFit, 3>& fits, const std::array<double, 3>& form_params,
                          const std::vector<std::pair<double, double>>& thesis_walk_s) {
  double lo = st.speed_min, hi = st.speed_max;
  for (const ScalingRun& r : runs) lo = std::min(lo, r.speed), hi = std::max(hi, r.speed);
  const double half_w = 0.006 * std::max(hi - lo, 0.1);
  std::vector<PlotSpec> panels;
  for (int gi = 0; gi < 3; ++gi) {
    const std::string g = kScalingGains[gi];
    PlotSpec p;
    p.title = g + " vs speed (fits thin-dashed where extrapolated)";
    p.x_label = "speed multiplier x";
    p.y_label = "log10 " + g;
    bool labelled_seed[8] = {}, labelled_out = false, labelled_held = false;
    for (const ScalingRun& r : runs) {
      const std::size_t s = static_cast<std::size_t>(r.seed - st.first_seed) % 6;
      const double v = std::log10(r.outcome.best.at(g));
      if (r.heldout) {
        add_marker(p, r.speed, v, "#555555", labelled_held ? "" : "held-out optimum", half_w);
        labelled_held = true;
      } else if (r.enters_fit) {
        add_marker(p, r.speed, v, kSeedColors[s], labelled_seed[s] ? "" : "seed " + std::to_string(r.seed), half_w);
        labelled_seed[s] = true;
      } else {
        add_marker(p, r.speed, v, "#bbbbbb", labelled_out ? "" : "not walking (no fit)", half_w);
        labelled_out = true;
      }
    }
    // The fits solid over the speeds they were fitted on, dashed (thin) where extrapolated.
    double flo = hi, fhi = lo;
    for (const ScalingRun& r : runs)
      if (r.enters_fit) flo = std::min(flo, r.speed), fhi = std::max(fhi, r.speed);
    auto curve = [&](const std::string& label, const std::string& color, auto f) {
      PlotSeries in{label, {}, {}, color, 2.0, false};
      PlotSeries below{"", {}, {}, color, 1.0, true}, above = below;
      for (int i = 0; i <= 100; ++i) {
        const double x = lo + (hi - lo) * i / 100.0, v = std::log10(f(x));
        PlotSeries& s = x < flo ? below : x > fhi ? above : in;
        s.x.push_back(x), s.y.push_back(v);
      }
      // Join the pieces so the curve has no gaps.
      if (!below.x.empty() && !in.x.empty()) below.x.push_back(in.x.front()), below.y.push_back(in.y.front());
      if (!above.x.empty() && !in.x.empty()) above.x.insert(above.x.begin(), in.x.back()), above.y.insert(above.y.begin(), in.y.back());
      for (PlotSeries* s : {&in, &below, &above})
        if (s->x.size() >= 2) p.series.push_back(*s);
    };
    if (fits[gi].ok) {
      const PowerLawFit& pl = fits[gi].pooled;
      curve("power law fit", "#d62728", [&](double x) { return pl.a * std::pow(x, pl.k); });
    }
    if (std::isfinite(form_params[gi]) && form_params[gi] > 0) {
      const double c = form_params[gi];
      curve("thesis form fit", "#17becf", [&](double x) {
        return g == "B_knee" ? std::pow(c, 1.0 / (x * x)) : c * std::pow(x, g == "B_ankle" ? 3.0 : 2.0);
      });
    }
    PlotSeries th{std::string("thesis ") + thesis_scaling_formula(g), {}, {}, "#000000", 1.5, true};
    for (int i = 0; i <= 50; ++i) {
      const double x = lo + (hi - lo) * i / 50.0;
      th.x.push_back(x), th.y.push_back(std::log10(thesis_scaling_gain(g, x)));
    }
    p.series.push_back(th);
    panels.push_back(p);
  }
  PlotSpec w;
  w.title = "walk time of the optimum (final trial, first search phase)";
  w.x_label = "speed multiplier x";
  w.y_label = "walk time [s]";
  bool labelled[8] = {};
  for (const ScalingRun& r : runs) {
    const std::size_t s = static_cast<std::size_t>(r.seed - st.first_seed) % 6;
    add_marker(w, r.speed, r.outcome.per_condition.front().final_trial.walk_time_s, kSeedColors[s],
               labelled[s] ? "" : "seed " + std::to_string(r.seed), half_w);
    labelled[s] = true;
  }
  PlotSeries tw{"thesis scheme's gains", {}, {}, "#000000", 1.5, true};
  for (const auto& [x, t] : thesis_walk_s) tw.x.push_back(x), tw.y.push_back(t);
  if (!tw.x.empty()) w.series.push_back(tw);
  panels.push_back(w);
  return render_svg_grid(panels, 2, 520.0, 340.0);
}

}  // namespace

ScalingLawsResult run_scaling_laws(const ScalingLawsRequest& request, const TrialContext& ctx) {
  const ScalingLawsSettings& st = request.settings;
  ScalingLawsResult result;
  const int threads = resolve_thread_count(st.threads);
  const auto t0 = std::chrono::steady_clock::now();

  // --- Batch 1: the grid and the held-out speeds, every seed.
  std::vector<double> grid;
  for (int i = 0;; ++i) {
    const double x = round6(st.speed_min + i * st.speed_step);
    if (x > st.speed_max + 1e-9) break;
    grid.push_back(x);
  }
  std::vector<ScalingRun> runs;
  auto add_speed = [&](double x, bool heldout) {
    for (std::size_t s = 0; s < st.seeds; ++s) {
      ScalingRun r;
      r.speed = x;
      r.seed = st.first_seed + s;
      r.heldout = heldout;
      runs.push_back(std::move(r));
    }
  };
  for (double x : grid) add_speed(x, false);
  for (double h : st.heldout) add_speed(h, true);
  if (st.strategy == StudyStrategy::full) {
    std::unique_ptr<Progress> progress;
    if (request.progress) progress = std::make_unique<Progress>("scaling-laws", runs.size() * st.budget);
    run_jobs(runs, 0, st, ctx, progress.get());
    if (progress) progress->finish();

    // --- Beyond speed_max, while an optimum at the last speed still walks.
    double last = grid.empty() ? st.speed_max : grid.back();
    auto walks_at = [&](double x) {
      for (const ScalingRun& r : runs)
        if (!r.heldout && r.speed == x && r.enters_fit) return true;
      return false;
    };
    while (walks_at(last) && round6(last + st.speed_step) <= st.speed_cap + 1e-9) {
      last = round6(last + st.speed_step);
      grid.push_back(last);
      const std::size_t first = runs.size();
      add_speed(last, false);
      run_jobs(runs, first, st, ctx, nullptr);
    }
  } else {
    // --- Fast: a chain per seed up the speeds to speed_cap (experiments/studies/speed_chains.hpp).
    std::vector<double> chain = grid;
    for (double x = round6((grid.empty() ? st.speed_min - st.speed_step : grid.back()) + st.speed_step);
         x <= st.speed_cap + 1e-9; x = round6(x + st.speed_step))
      chain.push_back(x);
    std::vector<std::uint64_t> seeds;
    for (std::size_t s = 0; s < st.seeds; ++s) seeds.push_back(st.first_seed + s);
    std::unique_ptr<Progress> progress;
    if (request.progress)
      progress = std::make_unique<Progress>("scaling-laws (at most)", runs.size() * fast_budget(st));
    const SpeedOptimise optimise = [&](double speed, std::uint64_t seed, const ParamRow& warm) {
      GainSearchSpec spec = make_spec(st, speed, seed);
      spec.optimizer.budget = fast_budget(st);
      spec.early_stop = true;
      if (warm.size() == spec.space.size()) spec.optimizer.initial_points = {warm};
      if (progress) spec.optimizer.on_evaluation = [&progress](const HistoryEntry&) { progress->tick(); };
      return run_gain_search(spec, ctx);
    };
    const std::vector<SpeedRun> chained =
        run_speed_chains(chain, seeds, st.heldout, st.patience, st.threads, optimise,
                         [](const GainSearchOutcome& o) { return o.final_walks; });
    if (progress) progress->finish();
    runs.clear();
    for (const SpeedRun& c : chained) {
      ScalingRun r;
      r.speed = c.speed;
      r.seed = c.seed;
      r.heldout = c.heldout;
      r.warm_started = c.warm_started;
      r.outcome = c.outcome;
      r.enters_fit = !c.heldout && c.walks;
      runs.push_back(std::move(r));
      if (!c.heldout && std::find(grid.begin(), grid.end(), c.speed) == grid.end()) grid.push_back(c.speed);
    }
    std::sort(grid.begin(), grid.end());
  }
  // Runs in speed order for the tables (held-out after the grid).
  std::stable_sort(runs.begin(), runs.end(), [](const ScalingRun& a, const ScalingRun& b) {
    return a.heldout != b.heldout ? !a.heldout : a.speed < b.speed;
  });

  // --- Fits.
  nlohmann::ordered_json fits;
  std::array<ScalingGainFit, 3>& gfits = result.fits;
  std::array<double, 3>& form_params = result.form_params;
  form_params = {kNaN, kNaN, kNaN};
  for (int g = 0; g < 3; ++g) fits[kScalingGains[g]] = fit_gain(kScalingGains[g], runs, st, gfits[g], &form_params[g]);

  // --- Fixed gains: thesis scheme at every grid speed; laws and thesis scheme at held-out speeds.
  const ParameterSpace space = parse_search_space(kScalingSpace);
  std::vector<FixedGains> fixed;
  auto row_of = [&](double a, double k, double b) {
    ParamRow r;
    r.values = {{"B_ankle", a}, {"B_knee", k}, {"B_ankle_bis", b}};
    return r;
  };
  auto thesis_row = [&](double x) { return row_of(thesis_scaling_gain("B_ankle", x), thesis_scaling_gain("B_knee", x), thesis_scaling_gain("B_ankle_bis", x)); };
  for (double x : grid) fixed.push_back({"thesis_scheme", x, thesis_row(x), 0});
  const bool law_ok = gfits[0].ok && gfits[1].ok && gfits[2].ok;
  const bool form_ok = std::isfinite(form_params[0]) && std::isfinite(form_params[1]) && std::isfinite(form_params[2]);
  auto clamp_row = [&](ParamRow r) {
    for (auto& [n, v] : r.values) v = std::clamp(v, space.dimension(n).lower, space.dimension(n).upper);
    return r;
  };
  for (double h : st.heldout) {
    fixed.push_back({"thesis_scheme", h, thesis_row(h), 0});
    if (law_ok) {
      double v[3];
      for (int g = 0; g < 3; ++g) v[g] = gfits[g].pooled.a * std::pow(h, gfits[g].pooled.k);
      fixed.push_back({"power_law", h, clamp_row(row_of(v[0], v[1], v[2])), 0});
    }
    if (form_ok)
      fixed.push_back({"thesis_form_fit", h,
                       clamp_row(row_of(form_params[0] * h * h * h, std::pow(form_params[1], 1.0 / (h * h)),
                                        form_params[2] * h * h)),
                       0});
  }
  std::vector<TrialSetup> setups;
  for (FixedGains& f : fixed) {
    f.first = setups.size();
    for (TrialSetup& s : fixed_setups(f, st)) setups.push_back(std::move(s));
  }
  const std::vector<TrialResult> fixed_results = run_trials(setups, ctx, st.threads);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // --- Output.
  nlohmann::ordered_json settings;
  settings["space"] = kScalingSpace;
  settings["reflexes"] = "ankle (eq. 17) + knee (eq. 20, B_knee_rate 10, delta 0.1 s) + sagittal (eq. 25, CoM); hip, torso off";
  settings["objective"] = to_json(ScoreSettings{});
  settings["aggregate"] = "mean over the search phases";
  settings["strategy"] = to_string(st.strategy);
  settings["budget"] = st.budget;
  if (st.strategy == StudyStrategy::fast) {
    settings["budget_per_optimisation"] = fast_budget(st);
    settings["patience"] = st.patience;
  }
  settings["seeds"] = st.seeds;
  settings["first_seed"] = st.first_seed;
  settings["finalists"] = st.finalists;
  settings["grid"] = grid;
  settings["speed_cap"] = st.speed_cap;
  settings["heldout"] = st.heldout;
  settings["search_duration_s"] = st.search_duration_s;
  settings["final_duration_s"] = st.final_duration_s;
  settings["search_phases_rad"] = st.search_phases;
  settings["check_phases_rad"] = st.check_phases;
  settings["quick"] = st.quick;
  settings["fit_criterion"] =
      "an optimum enters the fits when its winner walks all of final_duration_s at every search phase";
  settings["law_prediction"] = "power law and thesis-form gains at a held-out speed are clamped into the search space";
  auto table = new_result_table(make_run_context(nlohmann::json::parse(settings.dump()), to_json(st.model.physics()),
                                                 st.first_seed, threads));
  table["command"] = request.command;
  table["settings"] = settings;

  std::size_t evaluations = 0, trials = setups.size();
  nlohmann::ordered_json jruns = nlohmann::ordered_json::array();
  for (const ScalingRun& r : runs) {
    const GainSearchOutcome& o = r.outcome;
    evaluations += o.optimization.evaluations;
    trials += o.trials_run;
    nlohmann::ordered_json e;
    e["speed"] = r.speed;
    e["seed"] = r.seed;
    e["heldout"] = r.heldout;
    e["enters_fit"] = r.enters_fit;
    e["best"] = o.best.to_json();
    put_number(e, "search_score", o.best_search_score);
    e["final_walks"] = o.final_walks;
    const FixedStats s = outcome_stats(o);
    nlohmann::ordered_json wt = nlohmann::ordered_json::array();
    for (const TrialResult& t : s.finals) wt.push_back(t.walk_time_s);
    e["final_walk_time_s"] = wt;
    put_number(e, "final_mean_score", s.final_mean_score);
    nlohmann::ordered_json cw = nlohmann::ordered_json::array();
    for (const TrialResult& t : s.checks) cw.push_back(t.walk_time_s);
    e["check_walk_time_s"] = cw;
    e["check_walk_share"] = s.check_share;
    put_number(e, "check_mean_score", s.check_mean_score);
    e["evaluations"] = o.optimization.evaluations;
    e["warm_started"] = r.warm_started;
    nlohmann::ordered_json first_walk = nullptr;
    for (std::size_t i = 0; i < o.optimization.history.size(); ++i)
      if (o.optimization.history[i].status == to_string(TrialStatus::walking)) {
        first_walk = i + 1;
        break;
      }
    e["evaluations_to_first_full_walk"] = first_walk;
    e["trials_run"] = o.trials_run;
    e["wall_time_s"] = o.wall_time_s;
    jruns.push_back(e);
  }
  table["runs"] = jruns;

  nlohmann::ordered_json jspeeds = nlohmann::ordered_json::array();
  for (const FixedGains& f : fixed) {
    if (f.label != "thesis_scheme" || std::find(grid.begin(), grid.end(), f.speed) == grid.end()) continue;
    nlohmann::ordered_json e;
    e["speed"] = f.speed;
    std::size_t entering = 0, total = 0;
    for (const ScalingRun& r : runs)
      if (!r.heldout && r.speed == f.speed) total++, entering += r.enters_fit;
    e["optima_walking"] = entering;
    e["optima"] = total;
    e["thesis_scheme"] = stats_json(fixed_stats(setups, fixed_results, f.first, st), f.gains);
    jspeeds.push_back(e);
  }
  table["speeds"] = jspeeds;
  table["fits"] = fits;

  nlohmann::ordered_json jheld = nlohmann::ordered_json::array();
  for (double h : st.heldout) {
    nlohmann::ordered_json e;
    e["speed"] = h;
    nlohmann::ordered_json opt = nlohmann::ordered_json::array();
    double worst_opt = std::numeric_limits<double>::infinity(), sum_opt = 0.0;
    std::size_t n_opt = 0;
    for (const ScalingRun& r : runs) {
      if (!r.heldout || r.speed != h) continue;
      const FixedStats s = outcome_stats(r.outcome);
      nlohmann::ordered_json o = stats_json(s, r.outcome.best);
      o["seed"] = r.seed;
      opt.push_back(o);
      worst_opt = std::min(worst_opt, s.check_mean_score);
      sum_opt += s.check_mean_score;
      ++n_opt;
    }
    e["optimised"] = opt;
    put_number(e, "optimised_mean_check_score", n_opt ? sum_opt / static_cast<double>(n_opt) : kNaN);
    bool any_walk = false;
    for (const auto& o : opt) any_walk = any_walk || o.at("check_walk_share").get<double>() > 0.0;
    if (!any_walk)
      e["note"] = "no optimum walks on at any check phase here: the comparison ranks how long each falls";
    for (const FixedGains& f : fixed) {
      if (f.speed != h) continue;
      const FixedStats s = fixed_stats(setups, fixed_results, f.first, st);
      nlohmann::ordered_json o = stats_json(s, f.gains);
      if (f.label != "thesis_scheme")
        o["walks_as_well_as_optimised"] = n_opt > 0 && s.check_mean_score >= worst_opt;
      e[f.label] = o;
    }
    if (!law_ok) e["power_law"] = {{"note", "no power law (too few walking optima)"}};
    if (!form_ok) e["thesis_form_fit"] = {{"note", "no thesis-form fit (too few walking optima)"}};
    jheld.push_back(e);
  }
  table["heldout"] = jheld;
  table["heldout_criterion"] =
      "walks_as_well_as_optimised: the law's mean score over the check phases is at least the worst optimised seed's";
  nlohmann::ordered_json timing;
  timing["wall_time_s"] = wall;
  timing["optimisations"] = runs.size();
  timing["evaluations"] = evaluations;
  timing["trials"] = trials;
  timing["threads"] = threads;
  table["timing"] = timing;

  if (request.figure) {
    std::vector<std::pair<double, double>> thesis_walk;
    for (const FixedGains& f : fixed)
      if (f.label == "thesis_scheme" && std::find(grid.begin(), grid.end(), f.speed) != grid.end())
        thesis_walk.push_back({f.speed, fixed_results[f.first].walk_time_s});
    result.figure_svg = render_figure(runs, st, gfits, form_params, thesis_walk);
  }
  for (const ScalingRun& r : runs) result.walking += r.enters_fit && !r.heldout;
  result.evaluations = evaluations;
  result.trials = trials;
  result.threads = threads;
  result.wall_time_s = wall;
  result.grid = grid;
  result.runs = std::move(runs);
  result.table = std::move(table);
  return result;
}

void write_scaling_laws(const ScalingLawsResult& result, const std::string& out_dir) {
  make_out_folder(out_dir, "--out");
  write_result_table(out_dir + "/scaling_laws.json", result.table);
  if (!result.figure_svg.empty()) {
    make_out_subfolder(out_dir + "/figures", "--out");  // inside the output folder, which exists
    write_text_atomic(out_dir + "/figures/scaling_laws.svg", result.figure_svg);
  }
}

}  // namespace walker
