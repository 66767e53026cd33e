#include "client/serve/design_views.h"

#include <stdexcept>

#include "client/design/design_figure_data.h"
#include "client/design/design_json.h"
#include "client/design/design_table.h"
#include "client/output/html_template.h"
#include "client/plot/plot_error.h"
#include "client/plot/render.h"
#include "client/serve/html_escape.h"
#include "client/serve/html_render.h"
#include "client/serve/http_types.h"

namespace hopsweep::serve {

using nlohmann::ordered_json;

ordered_json DesignListJson(store::ResultsStore& store) {
  ordered_json list = ordered_json::array();
  for (const store::DesignRow& row : store.Designs()) {
    const design::DesignSpec spec = design::ParseDesignSpec(row.spec_text, row.id);
    ordered_json item{{"id", row.id}, {"name", row.name}, {"objective", std::string(design::Name(spec.objective))},
                      {"finished", false}, {"evaluations", nullptr}, {"ehat", nullptr}};
    try {
      const design::StoredDesign d = design::LoadStoredDesign(store, row.id);
      item["finished"] = true;
      item["evaluations"] = d.run.evaluations.size();
      if (d.run.best) item["ehat"] = d.run.evaluations[*d.run.best].objective_J_per_m;
    } catch (const std::runtime_error&) {
      // not finished: listed as such; its page says what is missing
    }
    list.push_back(std::move(item));
  }
  return list;
}

std::optional<design::StoredDesign> FindDesign(store::ResultsStore& store, const std::string& id) {
  if (!store.Design(id)) return std::nullopt;
  try {
    return design::LoadStoredDesign(store, id);
  } catch (const std::runtime_error& e) {
    throw ApiError(409, e.what());
  }
}

std::string DesignPageHtml(const design::StoredDesign& d) {
  client::TemplateData data;
  data.set("id", d.row.id);
  data.set("name", d.row.name);
  data.set("summary", design::DesignSummary(d.spec, d.run));
  data.set("evaluations", std::to_string(d.run.evaluations.size()));
  const std::vector<std::vector<ordered_json>> best = design::BestDesignRows(d.spec, d.run);
  data.set("feasible", !best.empty());  // every figure needs a feasible design, as the best does
  data.set("no_feasible", design::NoFeasibleMessage(d.run));
  nlohmann::json cells = nlohmann::json::array();
  for (const std::vector<ordered_json>& row : best) cells.push_back(nlohmann::json(row));
  if (!best.empty()) data.set("table", RenderTable({"quantity", "value", "unit"}, cells));
  data.set("json_url", "/api/designs/" + EscapeUrlComponent(d.row.id));
  client::TemplateList figures;
  for (const plot::DesignFigureName& f : plot::kDesignFigures) {
    client::TemplateData figure;
    figure.set("name", std::string(f.name));
    figure.set("caption", std::string(f.caption));
    figure.set("url", "/api/designs/" + EscapeUrlComponent(d.row.id) + "/plots/" + f.name + ".svg");
    figures.push_back(figure);
  }
  data.set("figures", figures);
  return client::RenderTemplate("design_page", data);
}

std::string DesignFigureSvg(const design::StoredDesign& d, const std::string& name) {
  for (const plot::DesignFigureName& f : plot::kDesignFigures) {
    if (name != f.name) continue;
    try {
      const plot::FigureRequest request{d.row.id, plot::FigureKind::kCurves, "", "", "", {}};
      return plot::RenderFigureBytes(request, design::DesignFigure(d, name), plot::Device::kSvg);
    } catch (const plot::PlotError& e) {
      throw ApiError(404, "plot " + name + " of design " + d.row.id + " is not drawn: " + e.what());
    }
  }
  throw ApiError(404, "design " + d.row.id + " has no plot named " + name);
}

}  // namespace hopsweep::serve
