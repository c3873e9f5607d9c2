#include "run_pictures.hpp"

#include "cohort/render/render.hpp"

namespace cohort::mlab {

void write_pictures(const Plan& plan, const render::RunRecord& record, const std::string& png, const std::string& svg,
                    std::ostream& err) {
  render::RenderOptions options;
  options.title = plan.mission_name.empty() ? plan.overlay.scenario : plan.mission_name;
  std::string why;
  if (!png.empty() && !render::render_png(record, options, png, &why)) err << "mlab: " << why << "\n";
  if (!svg.empty() && !render::render_svg(record, options, svg, &why)) err << "mlab: " << why << "\n";
}

}  // namespace cohort::mlab
