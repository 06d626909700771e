// The viewer's fonts and style (see ui_fonts.hpp).
#include "viewer/ui_fonts.hpp"
#include "viewer/session/glyph_ranges.hpp"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>

namespace hymesh::viewer {

namespace {

UiFonts g_fonts;
ImVector<ImWchar> g_ranges, g_large_ranges;  // must outlive the atlas build

// The large caption font holds the text blocks of captions only (not box drawing, shapes or
// Latin Extended-A): at 30 px times a large scale the whole set would make a huge atlas.
constexpr ImWchar kLargeRanges[] = {0x0020, 0x00FF, 0x0370, 0x03FF, 0x2000, 0x209F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0xFFFD, 0xFFFD, 0};

constexpr float kBodyPx = 15, kScriptPx = 10.5f, kLargePx = 30;

void apply_style(float scale) {
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0;
  style.FrameRounding = 4;
  style.GrabRounding = 4;
  style.WindowBorderSize = 0;
  style.FramePadding = ImVec2(7, 4);
  style.ItemSpacing = ImVec2(7, 6);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.105f, 0.11f, 0.125f, 1);
  style.Colors[ImGuiCol_ChildBg] = ImVec4(0.085f, 0.09f, 0.1f, 1);
  style.Colors[ImGuiCol_Header] = ImVec4(0.2f, 0.3f, 0.42f, 0.8f);
  style.ScaleAllSizes(scale);
}

}  // namespace

const UiFonts& ui_fonts() { return g_fonts; }

void build_ui_fonts(float scale, const std::string& extra_text, bool backend_ready) {
  ImGuiIO& io = ImGui::GetIO();
  if (backend_ready) ImGui_ImplOpenGL3_DestroyFontsTexture();
  io.Fonts->Clear();
  io.FontGlobalScale = 1;
  g_fonts = UiFonts{};
  g_fonts.scale = scale;
  static const std::string path = find_ui_font();
  if (!path.empty()) {
    ImFontGlyphRangesBuilder builder;
    static_assert(sizeof(ImWchar) == sizeof(std::uint16_t), "the ranges are 16-bit, as ImGui 1.86's default ImWchar");
    builder.AddRanges(reinterpret_cast<const ImWchar*>(ui_glyph_ranges().data()));
    builder.AddText(extra_text.c_str(), extra_text.c_str() + extra_text.size());
    g_ranges.clear();
    builder.BuildRanges(&g_ranges);
    ImFontGlyphRangesBuilder large;
    large.AddRanges(kLargeRanges);
    large.AddText(extra_text.c_str(), extra_text.c_str() + extra_text.size());
    g_large_ranges.clear();
    large.BuildRanges(&g_large_ranges);
    g_fonts.body = io.Fonts->AddFontFromFileTTF(path.c_str(), kBodyPx * scale, nullptr, g_ranges.Data);
    g_fonts.script = io.Fonts->AddFontFromFileTTF(path.c_str(), kScriptPx * scale, nullptr, g_ranges.Data);
    g_fonts.large = io.Fonts->AddFontFromFileTTF(path.c_str(), kLargePx * scale, nullptr, g_large_ranges.Data);
    g_fonts.ttf = g_fonts.body && g_fonts.script && g_fonts.large;
  }
  if (!g_fonts.ttf) {
    static bool warned = false;
    if (!warned)
      std::fprintf(stderr, "hymesh-view: DejaVuSans.ttf not found (install fonts-dejavu-core or set HYMESH_UI_FONT); "
                           "Greek letters and math symbols show as '?'\n");
    warned = true;
    io.Fonts->Clear();
    ImFontConfig config;
    config.SizePixels = 13.0f * scale;
    g_fonts.body = g_fonts.script = g_fonts.large = io.Fonts->AddFontDefault(&config);
  }
  io.Fonts->Build();
  if (backend_ready) ImGui_ImplOpenGL3_CreateFontsTexture();
  apply_style(scale);
}

}  // namespace hymesh::viewer
