#include "score_rows.hpp"

#include <cmath>
#include <functional>
#include <limits>

namespace geoskel::bench {
namespace {

std::string pct(double share) { return format_cell("%.1f", 100.0 * share); }
std::string in_r(double value) {
  return std::isfinite(value) ? format_cell("%.3f", value) : std::string("inf");
}
std::string counted(std::size_t found, std::size_t truth) {
  return std::to_string(found) + "/" + std::to_string(truth);
}

/// The case with the largest (or smallest) value of `metric`, and that value.
struct Extreme {
  double value = 0.0;
  std::string where;
};

Extreme extreme(const std::vector<CaseScore>& cases,
                const std::function<double(const CaseScore&)>& metric,
                const std::function<bool(const CaseScore&)>& applies, bool largest) {
  Extreme e;
  e.value =
      largest ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (const auto& c : cases) {
    if (!applies(c)) continue;
    const double v = metric(c);
    if (largest ? !(v <= e.value) : !(v >= e.value)) {
      e.value = v;
      e.where = c.shape + " / " + c.condition;
    }
  }
  return e;
}

double mean_of(const std::vector<CaseScore>& cases,
               const std::function<double(const CaseScore&)>& metric,
               const std::function<bool(const CaseScore&)>& applies) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& c : cases) {
    if (!applies(c)) continue;
    sum += metric(c);
    ++n;
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

bool always(const CaseScore&) { return true; }
bool has_branches(const CaseScore& c) { return c.score.truth_branch_nodes > 0; }
bool is_clean(const CaseScore& c) { return c.clean; }

/// One summary line: how to compute it from a configuration's cases, and its target.
struct SummaryLine {
  std::string metric;
  std::string target;
  std::function<double(const std::vector<CaseScore>&)> value;
  std::function<bool(double)> passes;  ///< empty: informative, no target
  std::function<std::string(double)> show;
};

std::vector<SummaryLine> summary_lines() {
  using Cases = std::vector<CaseScore>;
  auto mean = [](const CaseScore& c) { return c.score.mean_distance_r; };
  auto p95 = [](const CaseScore& c) { return c.score.p95_distance_r; };
  auto exact_share = [](const Cases& cases, bool branches) {
    return mean_of(
        cases,
        [branches](const CaseScore& c) {
          return branches ? (c.score.branch_nodes == c.score.truth_branch_nodes ? 1.0 : 0.0)
                          : (c.score.endpoints == c.score.truth_endpoints ? 1.0 : 0.0);
        },
        always);
  };
  auto percent = [](double v) { return pct(v) + " %"; };
  auto radii = [](double v) { return in_r(v) + " r"; };
  return {
      {"mean distance, mean of cases", "<= 0.15 r",
       [=](const Cases& c) { return mean_of(c, mean, always); }, [](double v) { return v <= 0.15; },
       radii},
      {"mean distance, worst case", "<= 0.3 r",
       [=](const Cases& c) { return extreme(c, mean, always, true).value; },
       [](double v) { return v <= 0.3; }, radii},
      {"p95 distance, mean of cases", "<= 0.5 r",
       [=](const Cases& c) { return mean_of(c, p95, always); }, [](double v) { return v <= 0.5; },
       radii},
      {"p95 distance, worst case", "(info)",
       [=](const Cases& c) { return extreme(c, p95, always, true).value; }, nullptr, radii},
      {"coverage, lowest", ">= 97 %",
       [](const Cases& c) {
         return extreme(
                    c, [](const CaseScore& s) { return s.score.coverage; }, always, false)
             .value;
       },
       [](double v) { return v >= 0.97; }, percent},
      {"spurious length, highest", "<= 2 %",
       [](const Cases& c) {
         return extreme(
                    c, [](const CaseScore& s) { return s.score.spurious_share; }, always, true)
             .value;
       },
       [](double v) { return v <= 0.02; }, percent},
      {"branch-node count exact", ">= 90 % of cases",
       [=](const Cases& c) { return exact_share(c, true); }, [](double v) { return v >= 0.9; },
       percent},
      {"endpoint count exact", ">= 90 % of cases",
       [=](const Cases& c) { return exact_share(c, false); }, [](double v) { return v >= 0.9; },
       percent},
      {"branch-node error, mean (branching cases)", "(info)",
       [](const Cases& c) {
         return mean_of(
             c, [](const CaseScore& s) { return s.score.branch_position_error_r; }, has_branches);
       },
       nullptr, radii},
      {"branch-node error, worst", "<= 1 r",
       [](const Cases& c) {
         return extreme(
                    c, [](const CaseScore& s) { return s.score.branch_position_error_r; },
                    has_branches, true)
             .value;
       },
       [](double v) { return v <= 1.0; }, radii},
      {"radius error, mean of clean cases", "<= 10 %",
       [](const Cases& c) {
         return mean_of(
             c, [](const CaseScore& s) { return s.score.radius_error; }, is_clean);
       },
       [](double v) { return v <= 0.10; }, percent},
      {"radius error, worst clean case", "(info)",
       [](const Cases& c) {
         return extreme(
                    c, [](const CaseScore& s) { return s.score.radius_error; }, is_clean, true)
             .value;
       },
       nullptr, percent},
      {"seconds, total", "(info)",
       [](const Cases& c) {
         double total = 0.0;
         for (const auto& s : c) total += s.seconds;
         return total;
       },
       nullptr, [](double v) { return format_cell("%.1f", v); }},
  };
}

void note_worst(const std::string& name, const std::vector<CaseScore>& cases, TextTable& table) {
  auto mean = [](const CaseScore& c) { return c.score.mean_distance_r; };
  const Extreme worst_mean = extreme(cases, mean, always, true);
  const Extreme worst_cover = extreme(
      cases, [](const CaseScore& c) { return c.score.coverage; }, always, false);
  const Extreme worst_spur = extreme(
      cases, [](const CaseScore& c) { return c.score.spurious_share; }, always, true);
  const Extreme worst_branch = extreme(
      cases, [](const CaseScore& c) { return c.score.branch_position_error_r; }, has_branches,
      true);
  const Extreme worst_radius = extreme(
      cases, [](const CaseScore& c) { return c.score.radius_error; }, is_clean, true);
  std::size_t failed = 0;
  for (const auto& c : cases) failed += c.error.empty() ? 0 : 1;
  // A filtered run (--only) may hold no case of a kind: say so instead of printing -inf.
  auto described = [](const Extreme& e, const std::string& value, const char* unit) {
    return e.where.empty() ? std::string("n/a") : value + unit + " (" + e.where + ")";
  };
  table.notes.push_back(
      name + ": worst mean " + described(worst_mean, in_r(worst_mean.value), " r") +
      "; lowest coverage " + described(worst_cover, pct(worst_cover.value), " %") +
      "; most spurious " + described(worst_spur, pct(worst_spur.value), " %") +
      "; worst branch error " + described(worst_branch, in_r(worst_branch.value), " r") +
      "; worst clean radius error " + described(worst_radius, pct(worst_radius.value), " %") +
      "; extraction errors: " + std::to_string(failed) + ".");
}

}  // namespace

std::vector<std::string> case_header() {
  return {"shape",  "condition",  "points",   "mean r",   "p95 r",     "cover %",
          "spur %", "branch f/t", "ends f/t", "br-err r", "rad-err %", "s"};
}

std::vector<std::string> case_cells(const CaseScore& c) {
  const SkeletonScore& s = c.score;
  const std::string radius = std::isnan(s.radius_error) ? "n/a" : pct(s.radius_error);
  return {c.shape,
          c.condition + (c.error.empty() ? "" : " (error)"),
          std::to_string(c.points),
          in_r(s.mean_distance_r),
          in_r(s.p95_distance_r),
          pct(s.coverage),
          pct(s.spurious_share),
          counted(s.branch_nodes, s.truth_branch_nodes),
          counted(s.endpoints, s.truth_endpoints),
          s.truth_branch_nodes > 0 ? in_r(s.branch_position_error_r) : "-",
          radius,
          format_cell("%.2f", c.seconds)};
}

TextTable summary_table(const std::vector<std::string>& names,
                        const std::vector<std::vector<CaseScore>>& scores) {
  TextTable table;
  table.title = "Summary over the synthetic suite";
  table.header = {"metric", "target"};
  for (const auto& name : names) {
    table.header.push_back(name);
    table.header.push_back(name + " pass");
  }
  std::vector<std::size_t> passed(names.size(), 0);
  std::size_t targets = 0;
  for (const auto& line : summary_lines()) {
    std::vector<std::string> row{line.metric, line.target};
    targets += line.passes ? 1 : 0;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const double v = line.value(scores[i]);
      row.push_back(line.show(v));
      const bool ok = line.passes && line.passes(v);
      passed[i] += ok ? 1 : 0;
      row.push_back(line.passes ? (ok ? "pass" : "FAIL") : "");
    }
    table.rows.push_back(row);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    table.notes.push_back(names[i] + ": " + std::to_string(passed[i]) + " of " +
                          std::to_string(targets) + " targets met (" +
                          std::to_string(scores[i].size()) + " cases).");
  }
  for (std::size_t i = 0; i < names.size(); ++i) note_worst(names[i], scores[i], table);
  return table;
}

}  // namespace geoskel::bench
