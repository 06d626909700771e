// The GL 3.3 core renderer: draws a Scene through a Camera with a Palette into the currently
// bound framebuffer (camera.width x camera.height). It never creates a context: the headless
// OSMesa context and the GLFW viewer both make theirs current and call draw().
// Every layer is one buffer and one draw call: triangles and quads as unindexed triangles whose
// edges the fragment shader draws from barycentric coordinates (fill and edges in one pass); circles, segments, arrows and points as instanced quads
// shaded by signed distance (analytic anti-aliasing, real pixel widths); a Scene's fields (the
// density) first, under everything, as triangles coloured by a colour map in the fragment shader,
// each with its legend panel drawn after the insets; text (labels, the title)
// as textured quads from a glyph atlas of anti-aliased DejaVu Sans glyphs, each over a halo of the
// background colour, labels where scene/label_layout.hpp places them (moved ones with a leader
// line, overlapping ones dropped). A Scene's insets are drawn last, each in its corner panel
// (scene/figure_layout.hpp) cleared to the background and clipped by the scissor box, through its
// own camera; then its caption in a band below the picture. No paper equation: presentation only.
//
// The buffers are kept across frames: a layer whose content is what its buffer holds is not
// uploaded again (DrawStats counts what was), so an unchanged Scene uploads nothing. The fills,
// the big layers, are held in world coordinates relative to an origin of their own while float
// keeps them within a few thousandths of a pixel (the camera is then two uniforms: panning and
// zooming upload nothing), in chunks of items whose hashes tell which ones a step changed, and
// only those are uploaded. At deeper zooms, and for every other layer, world coordinates are
// transformed to pixels on the CPU in double (relative to the camera centre) before they become
// floats, culled to the viewport, so deep zooms show no jitter.
#pragma once
#include "render/gl_setup.hpp"
#include "render/glyph_atlas.hpp"
#include "scene/camera.hpp"
#include "scene/figure_layout.hpp"
#include "scene/scene.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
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
  std::size_t triangles = 0;  // fill triangles, quads counted as two (not culled when held in world coordinates)
  std::size_t instances = 0;  // circles + segments + arrows + points
  std::size_t glyphs = 0;          // glyphs of all text (each a halo and a glyph quad)
  std::size_t labels_moved = 0;    // labels placed off their anchors, with a leader line
  std::size_t labels_dropped = 0;  // labels in view left out: no free place (scene/label_layout.hpp)
  int draw_calls = 0;              // the insets' panels included
  // What went to the GPU: buffer stores written (whole or a range; the glyph atlas texture
  // counted too) and their bytes. 0 when nothing drawn differs from what the buffers held.
  int uploads = 0;
  std::size_t uploaded_bytes = 0;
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
  // One layer's buffer and what it holds. data: this frame's vertices (or instances); held: the
  // buffer's content, compared with data to skip the upload.
  template <class T>
  struct Layer {
    gl::VertexArray va;
    std::vector<T> data, held;
    bool held_valid = false;
    std::size_t drawn = 0;  // vertices or instances in the buffer to draw
  };
  // A fill layer (triangles or quads), in world coordinates relative to origin when world, its
  // data then kept whole across frames with one hash per chunk of items; else in pixels as any
  // layer. Ranges of data to upload (first, count in vertices) are gathered by collect.
  struct FillLayer : Layer<FillVertex> {
    bool world = false;
    Vec2 origin{0, 0};
    std::size_t items = 0;
    std::vector<std::uint64_t> chunk_hash;
    std::vector<std::pair<std::size_t, std::size_t>> dirty;
    bool whole = false;  // upload all of data
    float scale[2] = {1, 1}, offset[2] = {0, 0};  // fill.vert's u_scale, u_offset
  };
  using ShapeLayer = Layer<ShapeInstance>;
  // The layers of one pass of draw(): the picture, each inset, each legend, the caption band. Each
  // keeps its buffers across frames.
  struct Pass {
    Layer<FieldVertex> field;
    FillLayer triangles, quads;
    ShapeLayer circles, segments, arrows, points;
    ShapeLayer top_segments;  // segments drawn over the points (figure::drawn_over_points)
    Layer<TextVertex> text;
  };
  Pass& pass() { return *passes_[current_]; }
  void clear_layers();
  // Appends the scene's items, culled to the viewport, to the layers' data; labels as the
  // placement pass puts them, clear of each other and of the obstacles.
  void collect(const Scene& scene, const Camera& camera, const Palette& palette,
               const std::vector<figure::PixelBox>& obstacles);
  template <class Item, class Emit>
  void collect_fill(FillLayer& layer, const std::vector<Item>& items, const Camera& camera, Emit emit);
  void submit();  // uploads what changed, draws the layers in order
  // Clears box to the background and leaves the scissor test on, clipping to it.
  void clear_box(const figure::PixelBox& box, const Camera& camera, const Palette& palette);
  // An inset in its corner panel (scene/figure_layout.hpp), over what is drawn.
  void draw_inset(const SceneInset& inset, const figure::InsetFrame& frame, const Camera& camera,
                  const Palette& palette, float text_px);
  // Starts the next pass and runs fill on its cleared layers; when its text did not fit the glyph
  // atlas, clears the atlas and runs it again (std::runtime_error if it still does not fit).
  void collect_pass(const std::function<void()>& fill);
  // Text whose top-left corner is at (x, y), into the text layer (text_fits_ false if the atlas is full).
  void add_text(const std::string& text, float size_px, double x, double y, Role role);
  // A field's legend in its panel (scene/figure_layout.hpp), over what is drawn.
  void draw_legend(const SceneField& field, const figure::LegendFrame& frame, const Camera& camera,
                   const Palette& palette, float text_px);
  template <class T>
  void sync(Layer<T>& layer);  // uploads data unless the buffer holds it already
  void sync_fill(FillLayer& layer);
  void draw_fill(FillLayer& layer);
  void draw_field();
  void draw_shapes(ShapeLayer& layer);
  void draw_text();

  gl::Programs programs_;
  std::vector<std::unique_ptr<Pass>> passes_;
  std::size_t current_ = 0, next_pass_ = 0;
  GlyphAtlas atlas_;
  bool text_fits_ = true;
  unsigned atlas_texture_ = 0;
  int atlas_texture_height_ = 0;
  RenderOptions options_;
  DrawStats stats_;
};

}  // namespace hymesh::render
