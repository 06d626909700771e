// The GL 3.3 core renderer: draws a Scene through a Camera with a Palette into the currently
// bound framebuffer (camera.width x camera.height). It never creates a context: the headless
// OSMesa context and the GLFW viewer both make theirs current and call draw().
// World coordinates are transformed to pixels on the CPU in double (relative to the camera
// centre) before they become floats, so deep zooms show no jitter. Every layer is one buffer and
// one draw call: triangles and quads as unindexed triangles whose edges the fragment shader
// draws from barycentric coordinates; circles, segments, arrows and points as instanced quads
// shaded by signed distance (analytic anti-aliasing, real pixel widths); a Scene's fields (the
// density) first, under everything, as triangles coloured by a colour map in the fragment shader,
// each with its legend panel drawn after the insets; text (labels, the title)
// as textured quads from a glyph atlas of anti-aliased DejaVu Sans glyphs, each over a halo of the
// background colour, labels where scene/label_layout.hpp places them (moved ones with a leader
// line, overlapping ones dropped). A Scene's insets are drawn last, each in its corner panel
// (scene/figure_layout.hpp) cleared to the background and clipped by the scissor box, through its
// own camera; then its caption in a band below the picture. No paper equation: presentation only.
#pragma once
#include "render/glyph_atlas.hpp"
#include "scene/camera.hpp"
#include "scene/figure_layout.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hymesh::render {

// The shader sources embedded by cmake/embed_shaders.cmake, looked up by file name
// ("fill.vert"); throws std::runtime_error naming the missing file.
std::string_view embedded_shader(std::string_view file_name);

struct RenderOptions {
  bool clear = true;       // fill the framebuffer with the palette background first
  bool draw_title = true;  // the scene title as text at the top-left corner
  // (the Scene's caption, if any, is always drawn, in its band below the picture)
};

// What the last draw() sent to GL (after culling to the viewport).
struct DrawStats {
  std::size_t triangles = 0;  // fill triangles, quads counted as two
  std::size_t instances = 0;  // circles + segments + arrows + points
  std::size_t glyphs = 0;          // glyphs of all text (each a halo and a glyph quad)
  std::size_t labels_moved = 0;    // labels placed off their anchors, with a leader line
  std::size_t labels_dropped = 0;  // labels in view left out: no free place (scene/label_layout.hpp)
  int draw_calls = 0;              // the insets' panels included
};

class Renderer {
 public:
  // Needs a current GL 3.3 core context; compiles the shader programs (std::runtime_error with
  // the shader name and the compiler log if one fails).
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  void draw(const Scene& scene, const Camera& camera, const Palette& palette);
  void set_options(const RenderOptions& options) { options_ = options; }
  const RenderOptions& options() const { return options_; }
  const DrawStats& last_stats() const { return stats_; }

  struct FillVertex {
    float x, y;             // pixels, y down
    std::uint32_t packed;   // role | flags << 8
  };
  struct ShapeInstance {
    float x0, y0, x1, y1;   // pixels, y down
    float radius;           // circle radius in pixels
    std::uint32_t packed;   // role | kind << 8
  };
  struct FieldVertex {
    float x, y;             // pixels, y down
    float t;                // the value mapped to [0, 1] (scene/field.hpp)
  };
  struct TextVertex {
    float x, y;             // pixels, y down
    float u, v;             // texels of the glyph atlas
    std::uint32_t packed;   // role | flags << 8
  };

 private:
  struct FillLayer { unsigned vao = 0, vbo = 0; std::size_t capacity = 0; std::vector<FillVertex> data; };
  struct ShapeLayer { unsigned vao = 0, vbo = 0; std::size_t capacity = 0; std::vector<ShapeInstance> data; };
  void set_uniforms(const Palette& palette, const Camera& camera);
  void clear_layers();
  // Appends the scene's items, culled to the viewport, to the layers' data; labels as the
  // placement pass puts them, clear of each other and of the obstacles.
  void collect(const Scene& scene, const Camera& camera, const Palette& palette,
               const std::vector<figure::PixelBox>& obstacles);
  void submit();  // draws the layers in order
  // Clears box to the background and leaves the scissor test on, clipping to it.
  void clear_box(const figure::PixelBox& box, const Camera& camera, const Palette& palette);
  // An inset in its corner panel (scene/figure_layout.hpp), over what is drawn.
  void draw_inset(const SceneInset& inset, const figure::InsetFrame& frame, const Camera& camera,
                  const Palette& palette, float text_px);
  // Runs fill on cleared layers; when its text did not fit the glyph atlas, clears the atlas and
  // runs it again (std::runtime_error if it still does not fit).
  void collect_pass(const std::function<void()>& fill);
  // Text whose top-left corner is at (x, y), into the text layer (text_fits_ false if the atlas is full).
  void add_text(const std::string& text, float size_px, double x, double y, Role role);
  // A field's legend in its panel (scene/figure_layout.hpp), over what is drawn.
  void draw_legend(const SceneField& field, const figure::LegendFrame& frame, const Camera& camera,
                   const Palette& palette, float text_px);
  void draw_fill(FillLayer& layer);
  void draw_field();
  void draw_shapes(ShapeLayer& layer);
  void draw_text();

  unsigned fill_program_ = 0, sdf_program_ = 0, text_program_ = 0, field_program_ = 0;
  struct FieldLayer { unsigned vao = 0, vbo = 0; std::size_t capacity = 0; std::vector<FieldVertex> data; };
  FieldLayer field_;
  FillLayer triangles_, quads_;
  struct TextLayer { unsigned vao = 0, vbo = 0; std::size_t capacity = 0; std::vector<TextVertex> data; };
  TextLayer text_;
  GlyphAtlas atlas_;
  bool text_fits_ = true;
  unsigned atlas_texture_ = 0;
  int atlas_texture_height_ = 0;
  ShapeLayer circles_, segments_, arrows_, points_;
  ShapeLayer top_segments_;  // segments drawn over the points (figure::drawn_over_points)
  RenderOptions options_;
  DrawStats stats_;
};

}  // namespace hymesh::render
