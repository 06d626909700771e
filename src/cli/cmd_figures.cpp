// `hymesh figures`: regenerates every figure of screenshots/ from the shipped domains (the
// paper's Figs. 2-8 and the stage figures the README shows).
#include "cli/commands.hpp"
#include "headless/headless.hpp"
#include "stages/pipeline.hpp"
#include <cstdio>
#include <filesystem>

namespace hymesh {

int cmd_figures(const std::vector<std::string>& argv) {
  Args args(argv, {"--out", "--domains"}, {"--help"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh figures [--out DIR] [--domains DIR]\n"
              "Regenerates the figures of screenshots/ (default --out screenshots, --domains\n"
              "lessons/domains, both relative to the working directory: run it from the repository root).");
    return 0;
  }
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  std::filesystem::path out = args.value("--out").value_or("screenshots");
  std::filesystem::path domains = args.value("--domains").value_or("lessons/domains");
  std::filesystem::create_directories(out);
  Palette light = light_palette();
  auto figure = [&](const std::string& domain, const std::string& name, auto&& place, std::optional<BBox> view) {
    auto d = load_domain((domains / (domain + ".json")).string(), {});
    Pipeline p(d, PipelineOptions{false});
    place(p);
    std::string path = (out / name).string();
    headless::render_scene_to_file(p.draw(), path, 1200, 900, light, view);
    std::printf("%s\n", path.c_str());
  };
  auto to_end = [](Pipeline& p) { p.run_to_end(); };
  for (const char* dom : {"square-hole", "annulus", "naca0012", "binaca0012", "e211"})
    figure(dom, std::string("sample-") + dom + ".png", to_end, std::nullopt);
  BBox airfoil_box;
  airfoil_box.add({-0.1, -0.4});
  airfoil_box.add({1.1, 0.4});
  figure("naca0012", "sample-naca0012-airfoil.png", to_end, airfoil_box);
  BBox leading_edge;
  leading_edge.add({-0.01, -0.03});
  leading_edge.add({0.05, 0.03});
  figure("naca0012", "sample-naca0012-leading-edge.png", to_end, leading_edge);
  figure("naca0012", "sample-naca0012-midway.png", [](Pipeline& p) { p.seek(120); }, airfoil_box);
  return 0;
}

}  // namespace hymesh
