// Rasterizing a field for the SVG writer (see svg_field.hpp). stb_image_write is compiled here as
// a private (static) copy, so the core needs no library for it.
#include "io/svg_field.hpp"

#include "scene/field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wcast-qual"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#pragma GCC diagnostic ignored "-Wuseless-cast"
#pragma GCC diagnostic ignored "-Wshadow"
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace hymesh {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

std::string base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = std::uint32_t(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= std::uint32_t(static_cast<unsigned char>(bytes[i + 2]));
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

}  // namespace

std::string svg_field_image(const SceneField& field, const Camera& cam) {
  // The field's pixel box within the viewport.
  std::vector<Vec2> px(field.points.size());
  double x0 = cam.width, y0 = cam.height, x1 = 0, y1 = 0;
  for (std::size_t k = 0; k < px.size(); ++k) px[k] = cam.to_pixel(field.points[k]);
  for (const auto& t : field.triangles)
    for (std::uint32_t v : t) {
      x0 = std::min(x0, px[v].x), y0 = std::min(y0, px[v].y);
      x1 = std::max(x1, px[v].x), y1 = std::max(y1, px[v].y);
    }
  const int ix0 = std::max(0, int(std::floor(x0))), iy0 = std::max(0, int(std::floor(y0)));
  const int ix1 = std::min(cam.width, int(std::ceil(x1))), iy1 = std::min(cam.height, int(std::ceil(y1)));
  if (ix1 <= ix0 || iy1 <= iy0) return "";
  const int w = ix1 - ix0, h = iy1 - iy0;
  std::vector<float> t_at(std::size_t(w) * std::size_t(h), -1.0f);
  for (const auto& tri : field.triangles) {
    const Vec2 a = px[tri[0]], b = px[tri[1]], c = px[tri[2]];
    const double area = cross(b - a, c - a);
    if (area == 0) continue;
    const double ta = field_parameter(field, field.values[tri[0]]), tb = field_parameter(field, field.values[tri[1]]),
                 tc = field_parameter(field, field.values[tri[2]]);
    const int bx0 = std::max(ix0, int(std::floor(std::min({a.x, b.x, c.x})))),
              bx1 = std::min(ix1 - 1, int(std::ceil(std::max({a.x, b.x, c.x})))),
              by0 = std::max(iy0, int(std::floor(std::min({a.y, b.y, c.y})))),
              by1 = std::min(iy1 - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = by0; y <= by1; ++y)
      for (int x = bx0; x <= bx1; ++x) {
        const Vec2 p{x + 0.5, y + 0.5};
        const double la = cross(b - p, c - p) / area, lb = cross(c - p, a - p) / area, lc = 1 - la - lb;
        if (la < 0 || lb < 0 || lc < 0) continue;
        t_at[std::size_t(y - iy0) * std::size_t(w) + std::size_t(x - ix0)] = float(la * ta + lb * tb + lc * tc);
      }
  }
  std::vector<unsigned char> rgba(t_at.size() * 4, 0);
  for (std::size_t k = 0; k < t_at.size(); ++k) {
    if (t_at[k] < 0) continue;
    const Rgba col = colour_map_colour(field.colour_map, t_at[k]);
    rgba[4 * k + 0] = static_cast<unsigned char>(std::lround(col.r * 255));
    rgba[4 * k + 1] = static_cast<unsigned char>(std::lround(col.g * 255));
    rgba[4 * k + 2] = static_cast<unsigned char>(std::lround(col.b * 255));
    rgba[4 * k + 3] = 255;
  }
  std::string png;
  stbi_write_png_to_func(append_bytes, &png, w, h, 4, rgba.data(), w * 4);
  return "<image class=\"" + std::string(role_name(field.role)) + "\" x=\"" + std::to_string(ix0) + "\" y=\"" +
         std::to_string(iy0) + "\" width=\"" + std::to_string(w) + "\" height=\"" + std::to_string(h) +
         "\" preserveAspectRatio=\"none\" href=\"data:image/png;base64," + base64(png) + "\"/>\n";
}

}  // namespace hymesh
