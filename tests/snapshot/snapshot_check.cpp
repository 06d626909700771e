// Implementation of the golden-file snapshot check (see snapshot_check.hpp).
#include "snapshot_check.hpp"

#include "headless/image_compare.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hymesh::snapshot {
namespace fs = std::filesystem;

headless::HeadlessContext& test_context() {
  static headless::HeadlessContext context;
  return context;
}

std::vector<std::uint8_t> render_figure(const Scene& scene, int width, int height,
                                        const Palette& palette, std::optional<BBox> view) {
  return test_context().render_rgba(scene, headless::figure_camera(scene, width, height, view),
                                    palette);
}

bool update_requested() {
  const char* v = std::getenv("HYMESH_UPDATE_SNAPSHOTS");
  if (!v || std::string(v) != "1") return false;
  // Goldens rewritten in CI would make every snapshot test pass whatever the drawing.
  const char* ci = std::getenv("CI");
  if (ci && *ci) throw std::runtime_error("HYMESH_UPDATE_SNAPSHOTS=1 is refused when CI is set: update goldens by hand");
  return true;
}

std::string golden_path(const std::string& file_name) {
  return (fs::path(HYMESH_SOURCE_DIR) / "tests" / "snapshots" / file_name).string();
}

std::string failure_path(const std::string& file_name) {
  const fs::path dir = fs::path(HYMESH_BINARY_DIR) / "snapshot_failures";
  fs::create_directories(dir);
  return (dir / file_name).string();
}

namespace {

std::string read_file(const std::string& path, bool& found) {
  std::ifstream in(path, std::ios::binary);
  found = static_cast<bool>(in);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

void check_snapshot(const std::string& name, const Scene& scene, int width, int height,
                    const Palette& palette, std::optional<BBox> view) {
  INFO("snapshot " << name);
  const std::string text = to_text(scene);
  const std::vector<std::uint8_t> rgba = render_figure(scene, width, height, palette, view);
  const std::string png_golden = golden_path(name + ".png");
  const std::string txt_golden = golden_path(name + ".txt");
  if (update_requested()) {
    fs::create_directories(fs::path(png_golden).parent_path());
    headless::write_png(png_golden, rgba, width, height);
    write_file(txt_golden, text);
    WARN("rewrote golden " << png_golden << " and " << txt_golden);
    return;
  }

  bool found = false;
  const std::string expected_text = read_file(txt_golden, found);
  INFO("missing goldens are made with HYMESH_UPDATE_SNAPSHOTS=1");
  REQUIRE(found);
  if (expected_text != text) {
    write_file(failure_path(name + ".actual.txt"), text);
    FAIL_CHECK("scene text differs from " << txt_golden << "; actual written to "
                                          << failure_path(name + ".actual.txt"));
  }

  REQUIRE(fs::exists(png_golden));
  int gw = 0, gh = 0;
  const std::vector<std::uint8_t> golden = headless::read_png(png_golden, gw, gh);
  const headless::ImageDiff diff = headless::compare_rgba(golden, gw, gh, rgba, width, height);
  if (!headless::images_match(diff)) {
    const std::string actual = failure_path(name + ".actual.png");
    headless::write_png(actual, rgba, width, height);
    if (diff.same_size) headless::write_png(failure_path(name + ".diff.png"), diff.diff_rgba, gw, gh);
    FAIL_CHECK("image differs from " << png_golden << ": " << diff.differing << " of "
                                     << diff.total << " pixels (max channel delta "
                                     << diff.max_delta << "); actual and diff in "
                                     << fs::path(actual).parent_path().string());
  }
}

}  // namespace hymesh::snapshot
