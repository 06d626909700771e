// The viewer's panels, one file each, every one an ImGui section drawn inside the current window
// that reads the session and the view of the ViewerApp and commands them. The three fixed
// windows (windows.cpp) hold them: left Domain, Warnings, Layers, View and Export; bottom the
// Timeline and the Narration; right Lesson, Quality, Element and Parameters. The Error panel and
// the hover readout float over the view, the help over everything; presentation mode shows only
// the view and its caption. Presentation only; no paper equation.
#pragma once
#include "io/math_text.hpp"

#include <imgui.h>

#include <string>
#include <vector>

namespace hymesh::viewer {

class ViewerApp;

// The windows around the view (windows.cpp).
void draw_left_window(ViewerApp& app);
void draw_bottom_window(ViewerApp& app);
void draw_right_window(ViewerApp& app);

// Sections of the left window.
void draw_domain_panel(ViewerApp& app);
void draw_warnings_panel(ViewerApp& app);  // nothing when there are no warnings
void draw_layers_panel(ViewerApp& app);
void draw_view_panel(ViewerApp& app);
void draw_export_panel(ViewerApp& app);
// Sections of the bottom window (a domain is loaded).
void draw_timeline_panel(ViewerApp& app);
void draw_narration_panel(ViewerApp& app);
// Sections of the right window.
void draw_lesson_panel(ViewerApp& app);  // in a lesson
void draw_exercise_panel(ViewerApp& app);  // predict the next step
void draw_quality_panel(ViewerApp& app);
void draw_element_panel(ViewerApp& app);
void draw_events_panel(ViewerApp& app);
void draw_parameters_panel(ViewerApp& app);
// Flow layout for rows of buttons and labels that must not run past the window's right edge:
// the next item goes on the current line when `width` more pixels fit there, else on a new one.
void same_line_if_fits(float width);
float button_width(const char* label);  // of ImGui::Button(label)
float text_width(const char* text);

// Math text (math_text_view.cpp): text with the subscripts and superscripts of io/math_text.hpp
// drawn smaller and lowered/raised, wrapped word by word at wrap_width. Positions are relative
// to the text's top-left corner. font null: the current font and size.
struct MathTextLayout {
  struct Piece {
    float x, y;
    ImFont* font;
    float size;
    std::string text;
  };
  std::vector<Piece> pieces;
  float width = 0, height = 0, line_height = 0;
};
MathTextLayout layout_math_text(const std::string& text, float wrap_width, bool code_spans = false, ImFont* font = nullptr,
                                float size = 0);
void draw_math_layout(ImDrawList* dl, ImVec2 origin, const MathTextLayout& layout, ImU32 color);
// At the cursor, wrapped at the content region's right edge, as ImGui::TextWrapped would (the
// space it takes reserved with a Dummy); color null: the style's text colour.
void math_text(const std::string& text, bool code_spans = false, const ImVec4* color = nullptr);

// Floating over the view.
void draw_error_panel(ViewerApp& app);
void draw_hover_overlay(ViewerApp& app);
// Over everything: every key and mouse binding (session/bindings.hpp), F1 or ?.
void draw_help_overlay(ViewerApp& app);
// Presentation mode (Tab): the current step's caption in large type and its narration (or the
// lesson beat's title), wrapped at the view's width, along the bottom of the view.
void draw_presentation_caption(ViewerApp& app);

}  // namespace hymesh::viewer
