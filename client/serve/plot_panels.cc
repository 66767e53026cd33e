#include "client/serve/plot_panels.h"

#include <algorithm>
#include <cstdlib>
#include <set>

namespace hopsweep::serve {
namespace {

bool Contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

std::string Join(const std::vector<std::string>& words, const std::string& sep) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

struct Axes {
  std::vector<std::string> varying;  // more than one value over the cells
  std::vector<std::string> numeric;  // of those, numbers set in every cell: usable as an axis
};

Axes FindAxes(const std::vector<PanelCell>& cells, const std::vector<std::string>& columns,
              const std::vector<std::string>& text_columns) {
  Axes axes;
  for (const std::string& col : columns) {
    std::set<std::string> values;
    bool unset = false;
    for (const PanelCell& c : cells) {
      const auto it = c.values.find(col);
      const std::string v = it == c.values.end() ? "" : it->second;
      values.insert(v);
      unset = unset || v.empty();
    }
    if (values.size() < 2) continue;
    axes.varying.push_back(col);
    if (!unset && !Contains(text_columns, col)) axes.numeric.push_back(col);
  }
  return axes;
}

// Orders texts as numbers when both are numbers, else as text.
bool ValueLess(const std::string& a, const std::string& b) {
  char* end_a = nullptr;
  char* end_b = nullptr;
  const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
  const bool numbers = !a.empty() && !b.empty() && *end_a == '\0' && *end_b == '\0';
  return numbers ? x < y : a < b;
}

// Cells grouped by their values of `by`, groups in increasing order of those values.
std::vector<std::pair<std::vector<std::string>, std::vector<std::size_t>>> GroupBy(
    const std::vector<PanelCell>& cells, const std::vector<std::string>& by) {
  std::map<std::vector<std::string>, std::size_t> index;
  std::vector<std::pair<std::vector<std::string>, std::vector<std::size_t>>> groups;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::vector<std::string> key;
    for (const std::string& col : by) {
      const auto it = cells[i].values.find(col);
      key.push_back(it == cells[i].values.end() ? "" : it->second);
    }
    const auto [it, inserted] = index.emplace(key, groups.size());
    if (inserted) groups.push_back({key, {}});
    groups[it->second].second.push_back(i);
  }
  std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.first.begin(), a.first.end(), b.first.begin(), b.first.end(), ValueLess);
  });
  return groups;
}

std::vector<std::pair<std::string, std::string>> Fixed(const std::vector<std::string>& by,
                                                       const std::vector<std::string>& values) {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < by.size(); ++i) out.emplace_back(by[i], values[i].empty() ? "none" : values[i]);
  return out;
}

std::string FixedText(const std::vector<std::pair<std::string, std::string>>& fixed) {
  std::vector<std::string> parts;
  for (const auto& [col, v] : fixed) parts.push_back(col + " = " + v);
  return parts.empty() ? "" : " (" + Join(parts, ", ") + ")";
}

// Adds up to the limit of panels of `kind`, one per group; says how many were left out.
void AddPanels(PanelPlan& plan, plot::FigureKind kind, const std::string& title,
               const std::vector<std::string>& by, const std::vector<std::pair<std::vector<std::string>,
               std::vector<std::size_t>>>& groups, const PanelLimits& limits, const std::string& x = "",
               const std::string& y = "") {
  const std::string kind_name(plot::Name(kind));
  std::size_t drawn = 0, too_many_curves = 0, single = 0;
  for (const auto& [values, members] : groups) {
    if (x.empty() && members.size() > limits.max_curves) {
      ++too_many_curves;
      continue;
    }
    if (!x.empty() && members.size() == 1) {  // a heatmap of one cell is a square of one colour
      ++single;
      continue;
    }
    if (drawn == limits.max_panels_per_kind) break;
    PlotPanel p;
    p.kind = kind;
    p.name = kind_name + "-" + std::to_string(++drawn);
    p.x_axis = x;
    p.y_axis = y;
    p.fixed = Fixed(by, values);
    p.caption = title + FixedText(p.fixed);
    p.cells = members;
    plan.panels.push_back(std::move(p));
  }
  if (drawn < groups.size()) {
    std::string note = kind_name + ": " + std::to_string(drawn) + " of " + std::to_string(groups.size()) + " panels drawn (" +
                       (by.empty() ? std::string("every cell in one") : "one per value of " + Join(by, ", ")) + ")";
    if (too_many_curves) note += "; " + std::to_string(too_many_curves) + " have more than " +
                                 std::to_string(limits.max_curves) + " curves";
    if (single) note += "; " + std::to_string(single) + " of one cell, a value in the optimum table";
    plan.notes.push_back(note + "; the query page selects any cells");
  }
}

std::vector<std::string> Without(const std::vector<std::string>& list, const std::vector<std::string>& drop) {
  std::vector<std::string> out;
  for (const std::string& s : list) {
    if (!Contains(drop, s)) out.push_back(s);
  }
  return out;
}

}  // namespace

PanelPlan PlanPanels(const std::vector<PanelCell>& cells, const std::vector<std::string>& columns,
                     const std::vector<std::string>& text_columns, const PanelLimits& limits) {
  PanelPlan plan;
  if (cells.empty()) return plan;
  const Axes axes = FindAxes(cells, columns, text_columns);

  // Curves along the first numeric axis (or none: one curve per cell of each panel); or, as the
  // paper's Fig. 3 draws them, one panel per physics model and apex height with one line per
  // cell, when that makes fewer panels of at most max_curves lines.
  const std::vector<std::string> along = axes.numeric.empty() ? std::vector<std::string>{}
                                                                : std::vector<std::string>{axes.numeric[0]};
  std::vector<std::string> curve_by = Without(axes.varying, along);
  auto curve_groups = GroupBy(cells, curve_by);
  if (Contains(axes.varying, "h")) {
    std::vector<std::string> fig3;
    for (const std::string& c : axes.varying) {
      if (Contains(text_columns, c)) fig3.push_back(c);
    }
    fig3.push_back("h");
    const auto groups = GroupBy(cells, fig3);
    const bool fit = std::all_of(groups.begin(), groups.end(), [&](const auto& g) { return g.second.size() <= limits.max_curves; });
    if (fit && groups.size() < curve_groups.size()) {
      curve_by = fig3;
      curve_groups = groups;
    }
  }
  AddPanels(plan, plot::FigureKind::kCurves, "e_hat along theta0, optimum marked", curve_by, curve_groups, limits);

  std::vector<std::pair<std::vector<std::string>, std::vector<std::size_t>>> motor_groups;
  for (const auto& group : curve_groups) {
    const bool limited = std::any_of(group.second.begin(), group.second.end(),
                                     [&](std::size_t i) { return cells[i].motor_limited; });
    if (limited) motor_groups.push_back(group);
  }
  if (!motor_groups.empty()) {
    AddPanels(plan, plot::FigureKind::kMotor, "motor-limited optimum, infeasible region shaded", curve_by, motor_groups, limits);
  }

  if (axes.numeric.size() < 2) {
    plan.notes.push_back("optimum and error heatmaps need two numeric cell columns that vary; this sweep varies " +
                         (axes.numeric.empty() ? std::string("none") : Join(axes.numeric, ", ")));
    return plan;
  }
  const std::string x = axes.numeric[0], y = axes.numeric[1];
  const std::vector<std::string> heat_by = Without(axes.varying, {x, y});
  const auto heat_groups = GroupBy(cells, heat_by);
  AddPanels(plan, plot::FigureKind::kOptimum, "theta0,opt over " + x + " and " + y + " with Eq. (41) contours", heat_by,
            heat_groups, limits, x, y);
  AddPanels(plan, plot::FigureKind::kErrors, "relative error s of Eq. (41) over " + x + " and " + y, heat_by, heat_groups,
            limits, x, y);
  return plan;
}

}  // namespace hopsweep::serve
