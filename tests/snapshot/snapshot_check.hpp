// Golden-file snapshot checks for figures: a Scene is compared twice, as text (to_text, exact,
// independent of Mesa) and as pixels (rendered headless, at most 0.1% of pixels may differ by
// more than 8 levels in a channel). Goldens live in tests/snapshots/NAME.png and NAME.txt;
// HYMESH_UPDATE_SNAPSHOTS=1 rewrites them. On a mismatch the actual image and a diff image are
// written to <build>/snapshot_failures/. Call from inside a Catch2 test case.
#pragma once
#include "headless/headless.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hymesh::snapshot {

void check_snapshot(const std::string& name, const Scene& scene, int width, int height,
                    const Palette& palette, std::optional<BBox> view = std::nullopt);

// The shared headless context of the test program, and rendering with the figure camera.
headless::HeadlessContext& test_context();
std::vector<std::uint8_t> render_figure(const Scene& scene, int width, int height,
                                        const Palette& palette, std::optional<BBox> view);

bool update_requested();                 // HYMESH_UPDATE_SNAPSHOTS=1; throws if CI is set too
std::string golden_path(const std::string& file_name);    // tests/snapshots/<file_name>
std::string failure_path(const std::string& file_name);   // <build>/snapshot_failures/<file_name>

}  // namespace hymesh::snapshot
