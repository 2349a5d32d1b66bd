#include "plan_view.hpp"

#include "text_format.hpp"

#include <sstream>

namespace ghostflow::cli {

namespace {

using json = nlohmann::json;

std::vector<std::string> row_of(const std::string& rank, const json& c) {
  const json& dt = c.value("dt_setting", json());
  const std::string dt_text = dt.is_string() ? "auto (" + format_number(c.value("dt", 0.0)) + ")" : format_number(c.value("dt", 0.0));
  return {rank,
          std::to_string(c.value("grid", 0)),
          std::to_string(c.value("mesh_n", 0)),
          c.value("integrator", std::string()),
          dt_text,
          format_number(c.value("predicted_error", 0.0)),
          format_number(c.value("run_time_s", 0.0)),
          format_number(c.value("companion_s", 0.0)),
          c.value("dominant_axis", std::string()),
          c.value("model", std::string())};
}

}  // namespace

TextTable plan_table(const json& answer) {
  TextTable t;
  t.header = {"RANK", "GRID", "MESH N", "INTEGRATOR", "DT", "PREDICTED ERROR", "RUN (s)", "+COMPANION (s)", "DOMINANT",
              "MODEL"};
  t.right = {false, true, true, false, false, true, true, true, false, false};
  if (answer.contains("choice")) t.rows.push_back(row_of("choice", answer["choice"]));
  int k = 1;
  for (const auto& c : answer.value("runner_ups", json::array())) t.rows.push_back(row_of(std::to_string(++k), c));
  return t;
}

std::string plan_text(const json& answer) {
  std::ostringstream out;
  out << "plan for " << answer.value("quantity", std::string("taylor_D")) << " within "
      << format_number(answer.value("tolerance", 0.0)) << " (relative), " << answer.value("considered", 0)
      << " resolutions considered, " << answer.value("refused", 0) << " refused by the spec or the limits\n";
  out << aligned_text(plan_table(answer));
  const json model = answer.value("model", json::object());
  out << "\nerror model: " << model.value("form", std::string()) << '\n';
  for (const char* term : {"grid", "mesh", "dt_first_order", "dt_second_order"})
    if (model.contains(term))
      out << "  " << term << ": " << format_number(model[term].value("constant", 0.0)) << " ("
          << model[term].value("source", std::string()) << ", " << model[term].value("observations", 0)
          << " observations)\n";
  return out.str();
}

json planned_job(const json& answer, double tolerance, const std::string& quantity) {
  const json& choice = answer.at("choice");
  json job = choice.at("job");
  job["outputs"]["error_estimate"] = {{"companion", choice.value("dominant_axis", std::string("grid"))},
                                      {"tolerance", tolerance},
                                      {"quantity", quantity}};
  return job;
}

}  // namespace ghostflow::cli
