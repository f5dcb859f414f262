#include "core/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/base/text_format.hpp"
#include "core/io/text_escape.hpp"
#include "core/report/measures_report.hpp"

namespace sfgm {
namespace {

std::string full(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const char* const kMethodColours[] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string polyline(const std::vector<std::pair<double, double>>& pts, const std::string& colour, double width,
                     double opacity = 1.0) {
  std::ostringstream o;
  o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\" stroke-opacity=\""
    << opacity << "\" points=\"";
  for (const auto& [x, y] : pts) o << fixed_decimals(x, 2) << ',' << fixed_decimals(y, 2) << ' ';
  o << "\"/>\n";
  return o.str();
}

}  // namespace

std::string learning_curve_csv(const std::vector<EpisodeSummary>& history) {
  std::ostringstream o;
  o << "episode,scenario,return,reward_sum,steps,success,status,epsilon,explored_steps\n";
  for (const EpisodeSummary& s : history)
    o << s.episode << ',' << csv_field(s.scenario) << ',' << full(s.return_value) << ',' << full(s.reward_sum) << ','
      << s.steps << ',' << (s.success ? 1 : 0) << ',' << status_name(s.status) << ',' << full(s.epsilon) << ','
      << s.explored_steps << '\n';
  return o.str();
}

std::string learning_curve_svg(const std::vector<EpisodeSummary>& history) {
  const double W = 800, H = 420, left = 60, right = 60, top = 30, bottom = 50;
  const double pw = W - left - right, ph = H - top - bottom;
  const std::size_t n = history.size();
  std::vector<double> ret(n), success(n);
  double lo = 0, hi = 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i >= 49 ? i - 49 : 0, b = i >= 99 ? i - 99 : 0;
    double r = 0, s = 0;
    for (std::size_t k = a; k <= i; ++k) r += history[k].return_value;
    for (std::size_t k = b; k <= i; ++k) s += history[k].success ? 1 : 0;
    ret[i] = r / static_cast<double>(i - a + 1);
    success[i] = s / static_cast<double>(i - b + 1);
    lo = std::min(lo, ret[i]);
    hi = std::max(hi, ret[i]);
  }
  const double span = std::max(1e-9, hi - lo);
  auto x_of = [&](std::size_t i) {
    return left + pw * (n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0);
  };
  std::vector<std::pair<double, double>> pr, ps, pe;
  for (std::size_t i = 0; i < n; ++i) {
    pr.push_back({x_of(i), top + ph * (1.0 - (ret[i] - lo) / span)});
    ps.push_back({x_of(i), top + ph * (1.0 - success[i])});
    pe.push_back({x_of(i), top + ph * (1.0 - history[i].epsilon)});
  }
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"#999\"/>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"18\" text-anchor=\"middle\">QL-SFGM training: " << n << " episodes</text>\n";
  o << "<text x=\"" << W / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">episode</text>\n";
  o << "<text x=\"12\" y=\"" << top + ph / 2 << "\" fill=\"#1f77b4\" transform=\"rotate(-90 12 " << top + ph / 2
    << ")\" text-anchor=\"middle\">return, eq. (21), mean of 50</text>\n";
  o << "<text x=\"" << W - 12 << "\" y=\"" << top + ph / 2 << "\" fill=\"#2ca02c\" transform=\"rotate(90 " << W - 12
    << ' ' << top + ph / 2 << ")\" text-anchor=\"middle\">success over last 100 / epsilon</text>\n";
  for (int k = 0; k <= 4; ++k) {
    const double y = top + ph * k / 4.0;
    o << "<text x=\"" << left - 4 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\" fill=\"#1f77b4\">"
      << fixed_decimals(hi - span * k / 4.0, 0) << "</text>\n";
    o << "<text x=\"" << left + pw + 4 << "\" y=\"" << y + 4 << "\" fill=\"#2ca02c\">"
      << fixed_decimals(1.0 - k / 4.0, 2) << "</text>\n";
    o << "<line x1=\"" << left << "\" x2=\"" << left + pw << "\" y1=\"" << y << "\" y2=\"" << y
      << "\" stroke=\"#eee\"/>\n";
  }
  o << "<text x=\"" << left << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">0</text>\n";
  o << "<text x=\"" << left + pw << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">" << (n ? n - 1 : 0)
    << "</text>\n";
  if (n > 0) {
    o << polyline(pr, "#1f77b4", 1.5) << polyline(ps, "#2ca02c", 1.5) << polyline(pe, "#aaaaaa", 1.0);
  }
  o << "<text x=\"" << left + 8 << "\" y=\"" << top + 14 << "\" fill=\"#1f77b4\">return</text>";
  o << "<text x=\"" << left + 70 << "\" y=\"" << top + 14 << "\" fill=\"#2ca02c\">success rate</text>";
  o << "<text x=\"" << left + 170 << "\" y=\"" << top + 14 << "\" fill=\"#888\">epsilon</text>\n</svg>\n";
  return o.str();
}

std::string trials_csv(const std::vector<TrialResult>& trials, bool heading_smoothness) {
  std::ostringstream o;
  o << "scenario,method,trial,seed,success,smoothness,time_s,status,path_length_m,min_person_distance_m,"
       "intimate_time_s,personal_time_s,partner_distance_mean_m,partner_comfort_share,partner_lost_events,"
       "collisions,mean_jerk_mps3,spl,time_ratio,min_ttc_s,near_misses,ped_extra_time_s,give_ways,"
       "partner_max_lag_m,wait_time_s"
    << (heading_smoothness ? ",heading_change_mean_deg,heading_change_std_deg\n" : "\n");
  for (const TrialResult& t : trials) {
    const EpisodeMetrics& m = t.metrics;
    int collisions = 0;
    for (const auto& [kind, k] : m.collisions_by_kind) collisions += k;
    o << csv_field(t.scenario) << ',' << csv_field(t.method) << ',' << t.trial << ',' << t.seed << ','
      << (m.success ? 1 : 0) << ',' << m.smoothness << ',' << fixed_decimals(m.time_s, 3) << ',' << csv_field(m.status)
      << ',' << fixed_decimals(m.path_length_m, 3) << ',' << fixed_decimals(m.min_person_distance_m, 3) << ','
      << fixed_decimals(m.intimate_time_s, 3) << ',' << fixed_decimals(m.personal_time_s, 3) << ','
      << fixed_decimals(m.partner_distance_mean_m, 3) << ',' << fixed_decimals(m.partner_comfort_share, 3) << ','
      << m.partner_lost_events << ',' << collisions << ',' << fixed_decimals(m.mean_jerk_mps3, 3) << ','
      << fixed_decimals(m.spl, 4) << ',' << fixed_decimals(m.time_ratio, 4) << ',' << fixed_decimals(m.min_ttc_s, 3)
      << ',' << m.near_misses << ',' << fixed_decimals(m.ped_extra_time_s, 3) << ',' << m.give_ways << ','
      << fixed_decimals(m.partner_max_lag_m, 3) << ',' << fixed_decimals(m.wait_time_s, 3);
    if (heading_smoothness)
      o << ',' << fixed_decimals(m.heading_change_mean_deg, 4) << ',' << fixed_decimals(m.heading_change_std_deg, 4);
    o << '\n';
  }
  return o.str();
}

std::optional<PaperRow> paper_row_for(const std::string& name) {
  if (name.find("narrow") != std::string::npos) return PaperRow{"(c)", 5.60, 4.29, 66.67, 15.60};
  if (name.find("outdoor") != std::string::npos) return PaperRow{"(b)", 10.90, 6.77, 63.33, 8.59};
  if (name.find("indoor") != std::string::npos) return PaperRow{"(a)", 4.53, 4.24, 70.00, 16.73};
  return std::nullopt;
}

namespace {

// The command, the policy, the trials, the scenarios and what each method is.
void write_report_header(std::ostream& o, const ReportContext& c) {
  o << "# QL-SFGM evaluation\n\n";
  o << "Generated by " << markdown_code(c.command) << ".\n\n";
  o << "- Policy: " << markdown_code(c.policy_file) << " (" << markdown_cell(c.policy_summary) << ")\n";
  o << "- Trials: " << c.evaluation.trials << " per scenario and method, evaluation seed " << c.evaluation.seed
    << "; every method runs the very same trial seeds. Threads: " << c.evaluation.threads
    << " (results do not depend on it).\n";
  o << "- Scenarios:";
  for (const std::string& f : c.scenario_files) o << " " << markdown_code(f);
  o << "\n";
  o << "Methods: **ql-sfgm** is the trained policy, greedy (eq. 18's top action per parameter among the actions "
       "it tried often enough, else the mid level); "
       "**fixed-mid** holds every parameter at level 13 of 25; **tuned-fixed** holds one parameter set found "
       "offline by black-box search on the training scenarios (the GA-tuned prior work the paper argues against)";
  if (c.tuned) {
    o << ": " << markdown_cell(c.tuned->method) << ", " << c.tuned->candidates_scored
      << " candidates, training-scenario score " << fixed_decimals(c.tuned->score, 2) << " (success "
      << fixed_decimals(c.tuned->success_percent, 1) << " %), levels";
    for (std::size_t i = 0; i < kParameterCount; ++i)
      o << (i ? ", " : " ") << parameter_name(parameter_at(i)) << "=" << c.tuned->levels[i];
  }
  o << ".\n\n";
}

// The scenarios in the order of their first summary.
std::vector<std::string> scenarios_in_order(const std::vector<MethodSummary>& summaries) {
  std::vector<std::string> order;
  for (const MethodSummary& m : summaries)
    if (std::find(order.begin(), order.end(), m.scenario) == order.end()) order.push_back(m.scenario);
  return order;
}

// The paper's Table III with our rows and, where the paper has one, its row.
void write_table_iii(std::ostream& o, const std::vector<MethodSummary>& summaries,
                     const std::vector<std::string>& order) {
  o << "## Table III: smoothness, successful trials, time to goal\n\n";
  o << "Smoothness: count of |[-1, 0, 1] * heading| > 30 deg per trial, mean +- standard deviation over all trials. "
       "Time: mean over the successful trials.\n\n";
  o << "| scenario | method | smoothness (times) | successful trials (%) | time (s) |\n|---|---|---|---|---|\n";
  for (const std::string& s : order) {
    for (const MethodSummary& m : summaries) {
      if (m.scenario != s) continue;
      o << "| " << markdown_cell(s) << " | " << markdown_cell(m.method) << " | " << fixed_decimals(m.smoothness_mean)
        << " +- " << fixed_decimals(m.smoothness_std) << " | " << fixed_decimals(m.success_percent) << " | "
        << (m.successes ? fixed_decimals(m.time_mean_s) : std::string("-")) << " |\n";
    }
    if (const auto p = paper_row_for(s))
      o << "| " << markdown_cell(s) << " | paper " << p->label << " | " << fixed_decimals(p->smoothness_mean) << " +- "
        << fixed_decimals(p->smoothness_std) << " | " << fixed_decimals(p->success_percent) << " | "
        << fixed_decimals(p->time_s) << " |\n";
  }
}

// Each scenario against the targets: success, the paper's smoothness, fixed-mid.
void write_targets_table(std::ostream& o, const std::vector<MethodSummary>& summaries,
                         const std::vector<std::string>& order) {
  o << "\n## Targets\n\n";
  o << "| scenario | success >= 90 % | smoothness <= paper | ql-sfgm smoother than fixed-mid at >= its success "
       "|\n|---|---|---|---|\n";
  for (const std::string& s : order) {
    const MethodSummary* q = nullptr;
    const MethodSummary* f = nullptr;
    for (const MethodSummary& m : summaries) {
      if (m.scenario != s) continue;
      if (m.method == "ql-sfgm") q = &m;
      if (m.method == "fixed-mid") f = &m;
    }
    if (!q) continue;
    const auto p = paper_row_for(s);
    o << "| " << markdown_cell(s) << " | " << (q->success_percent >= 90.0 ? "met" : "**missed**") << " ("
      << fixed_decimals(q->success_percent, 1) << " %) | ";
    if (p)
      o << (q->smoothness_mean <= p->smoothness_mean ? "met" : "**missed**") << " ("
        << fixed_decimals(q->smoothness_mean) << " vs " << fixed_decimals(p->smoothness_mean) << ")";
    else
      o << "n/a";
    o << " | ";
    if (f)
      o << ((q->smoothness_mean < f->smoothness_mean && q->success_percent >= f->success_percent) ? "met"
                                                                                                  : "**missed**")
        << " (" << fixed_decimals(q->smoothness_mean) << " at " << fixed_decimals(q->success_percent, 1) << " % vs "
        << fixed_decimals(f->smoothness_mean) << " at " << fixed_decimals(f->success_percent, 1) << " %)";
    else
      o << "n/a";
    o << " |\n";
  }
}

// Each method against each baseline on the same trials (when any was paired).
void write_paired_table(std::ostream& o, const std::vector<PairedComparison>& paired) {
  if (!paired.empty()) {
    o << "\n## Paired comparison (same trials)\n\n";
    o << "Every method runs the very same trials, so the per-trial difference removes the trial-to-trial "
         "spread. Smoothness difference = method minus baseline per trial (negative: the method is smoother), "
         "mean and 95 % confidence interval (Student t); an interval that contains 0 is no evidence either way.\n\n";
    o << "| scenario | method vs baseline | smoothness difference | 95 % CI | trials smoother / equal / rougher "
         "| success: both / only method / only baseline / neither |\n|---|---|---|---|---|---|\n";
    for (const PairedComparison& p : paired) {
      const double lo = p.smoothness_difference_mean - p.smoothness_difference_ci95;
      const double hi = p.smoothness_difference_mean + p.smoothness_difference_ci95;
      o << "| " << markdown_cell(p.scenario) << " | " << markdown_cell(p.method) << " vs " << markdown_cell(p.baseline)
        << " | " << fixed_decimals(p.smoothness_difference_mean) << " | [" << fixed_decimals(lo) << ", "
        << fixed_decimals(hi) << "]"
        << (hi < 0.0   ? " smoother"
            : lo > 0.0 ? " rougher"
                       : "")
        << " | " << p.smoother << " / " << p.equal << " / " << p.rougher << " | " << p.both_succeed << " / "
        << p.only_method << " / " << p.only_baseline << " / " << p.neither << " |\n";
    }
  }
}

// The extended social metrics and the benchmark's measures.
void write_social_table(std::ostream& o, const std::vector<MethodSummary>& summaries) {
  o << "\n## Extended social metrics (means over all trials)\n\n";
  o << "| scenario | method | path (m) | min person dist (m) | intimate time (s) | personal time (s) | partner dist "
       "(m) "
       "| partner comfort share | jerk (m/s^3) | collisions | partner lost | timeouts |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const MethodSummary& m : summaries)
    o << "| " << markdown_cell(m.scenario) << " | " << markdown_cell(m.method) << " | "
      << fixed_decimals(m.path_length_mean_m) << " | " << fixed_decimals(m.min_person_distance_mean_m) << " | "
      << fixed_decimals(m.intimate_time_mean_s) << " | " << fixed_decimals(m.personal_time_mean_s) << " | "
      << fixed_decimals(m.partner_distance_mean_m) << " | " << fixed_decimals(m.partner_comfort_share_mean) << " | "
      << fixed_decimals(m.mean_jerk_mps3) << " | " << m.collisions << " | " << m.partner_lost << " | " << m.timeouts
      << " |\n";
  o << "\n(min person distance is -1 where a scenario has no other people.)\n" << measures_markdown(summaries);
}

// The trajectory figures, one per scenario, and where the per-trial figures are.
void write_figure_links(std::ostream& o, const std::vector<std::string>& figure_files) {
  if (!figure_files.empty()) {
    o << "\n## Trajectories\n\n";
    for (const std::string& f : figure_files)
      o << "![" << markdown_cell(f) << "](" << markdown_link_target(f) << ")\n\n";
  }
  o << "Per-trial figures: `trials.csv`.\n";
}

}  // namespace

std::string report_markdown(const std::vector<MethodSummary>& summaries, const ReportContext& c) {
  std::ostringstream o;
  write_report_header(o, c);
  const std::vector<std::string> order = scenarios_in_order(summaries);
  write_table_iii(o, summaries, order);
  write_targets_table(o, summaries, order);
  write_paired_table(o, c.paired);
  write_social_table(o, summaries);
  write_figure_links(o, c.figure_files);
  return o.str();
}

std::string scenario_svg(const Scenario& s, const std::vector<TrialResult>& trials) {
  const double scale = 60.0, margin = 20.0, legend = 24.0;
  const double w = (s.bounds.max.x() - s.bounds.min.x()) * scale + 2 * margin;
  const double h = (s.bounds.max.y() - s.bounds.min.y()) * scale + 2 * margin + legend;
  auto X = [&](double x) { return margin + (x - s.bounds.min.x()) * scale; };
  auto Y = [&](double y) { return margin + legend + (s.bounds.max.y() - y) * scale; };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fixed_decimals(w, 0) << "\" height=\""
    << fixed_decimals(h, 0)
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<rect x=\"" << X(s.bounds.min.x()) << "\" y=\"" << Y(s.bounds.max.y()) << "\" width=\""
    << (s.bounds.max.x() - s.bounds.min.x()) * scale << "\" height=\"" << (s.bounds.max.y() - s.bounds.min.y()) * scale
    << "\" fill=\"none\" stroke=\"#ccc\"/>\n";
  auto points_attr = [&](const std::vector<Vec2>& ps) {
    std::string a;
    for (const Vec2& p : ps) a += fixed_decimals(X(p.x()), 1) + "," + fixed_decimals(Y(p.y()), 1) + " ";
    return a;
  };
  for (const Obstacle& ob : s.obstacles) {
    if (const auto* wall = std::get_if<WallObstacle>(&ob)) {
      o << "<" << (wall->closed ? "polygon" : "polyline")
        << " fill=\"none\" stroke=\"#333\" stroke-width=\"3\" points=\"" << points_attr(wall->points) << "\"/>\n";
    } else if (const auto* box = std::get_if<BoxObstacle>(&ob)) {
      std::vector<Vec2> corners;
      for (const Vec2& c : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)})
        corners.push_back(box->center + rotate(c.cwiseProduct(box->half_extents_m), box->angle_rad));
      o << "<polygon fill=\"#888\" points=\"" << points_attr(corners) << "\"/>\n";
    } else if (const auto* poly = std::get_if<PolygonObstacle>(&ob)) {
      o << "<polygon fill=\"#888\" points=\"" << points_attr(poly->vertices) << "\"/>\n";
    } else if (const auto* circle = std::get_if<CircleObstacle>(&ob)) {
      o << "<circle fill=\"#888\" cx=\"" << X(circle->center.x()) << "\" cy=\"" << Y(circle->center.y()) << "\" r=\""
        << circle->radius_m * scale << "\"/>\n";
    }
  }
  o << "<circle fill=\"#2ca02c\" fill-opacity=\"0.3\" stroke=\"#2ca02c\" cx=\"" << X(s.goal.position.x()) << "\" cy=\""
    << Y(s.goal.position.y()) << "\" r=\"" << s.goal.radius_m * scale << "\"/>\n";
  o << "<circle fill=\"black\" cx=\"" << X(s.robot_start.position.x()) << "\" cy=\"" << Y(s.robot_start.position.y())
    << "\" r=\"4\"/>\n";
  for (const PersonSpec& p : s.people) {
    o << "<circle fill=\"#ff7f0e\" fill-opacity=\"0.6\" cx=\"" << X(p.start.x()) << "\" cy=\"" << Y(p.start.y())
      << "\" r=\"" << p.radius_m * scale << "\"/>\n";
    if (!p.waypoints.empty()) {
      std::vector<Vec2> route{p.start};
      route.insert(route.end(), p.waypoints.begin(), p.waypoints.end());
      o << "<polyline fill=\"none\" stroke=\"#ff7f0e\" stroke-dasharray=\"4 3\" points=\"" << points_attr(route)
        << "\"/>\n";
    }
  }
  std::vector<std::string> methods;
  for (const TrialResult& t : trials)
    if (t.scenario == s.name && std::find(methods.begin(), methods.end(), t.method) == methods.end())
      methods.push_back(t.method);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const std::string colour = kMethodColours[m % 6];
    for (const TrialResult& t : trials) {
      if (t.scenario != s.name || t.method != methods[m]) continue;
      o << "<polyline fill=\"none\" stroke=\"#e377c2\" stroke-width=\"0.6\" stroke-opacity=\"0.35\" points=\""
        << points_attr(t.partner_path) << "\"/>\n";
      o << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.2\" stroke-opacity=\"0.5\" points=\""
        << points_attr(t.robot_path) << "\"/>\n";
      if (!t.metrics.success && !t.robot_path.empty())
        o << "<text x=\"" << X(t.robot_path.back().x()) - 4 << "\" y=\"" << Y(t.robot_path.back().y()) + 4
          << "\" fill=\"" << colour << "\">x</text>\n";
    }
    o << "<line x1=\"" << margin + 150 * static_cast<double>(m) << "\" y1=\"14\" x2=\""
      << margin + 150 * static_cast<double>(m) + 20 << "\" y2=\"14\" stroke=\"" << colour
      << "\" stroke-width=\"3\"/><text x=\"" << margin + 150 * static_cast<double>(m) + 25 << "\" y=\"18\">"
      << xml_text(methods[m]) << "</text>\n";
  }
  o << "<text x=\"" << w - margin << "\" y=\"18\" text-anchor=\"end\">" << xml_text(s.name)
    << " (x: failed trial end, pink: partner)</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace sfgm
