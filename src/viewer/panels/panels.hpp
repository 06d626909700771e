// The viewer's panels, one file each, every one an ImGui section drawn inside the current window
// that reads the session and the view of the ViewerApp and commands them. The three fixed
// windows (windows.cpp) hold them: left Domain, Warnings, Layers, View and Export; bottom the
// Timeline and the Narration; right Lesson, Quality, Element and Parameters. The Error panel and
// the hover readout float over the view, the help over everything; presentation mode shows only
// the view and its caption. Presentation only; no paper equation.
#pragma once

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
void draw_quality_panel(ViewerApp& app);
void draw_element_panel(ViewerApp& app);
void draw_events_panel(ViewerApp& app);
void draw_parameters_panel(ViewerApp& app);
// Flow layout for rows of buttons and labels that must not run past the window's right edge:
// the next item goes on the current line when `width` more pixels fit there, else on a new one.
void same_line_if_fits(float width);
float button_width(const char* label);  // of ImGui::Button(label)
float text_width(const char* text);

// Floating over the view.
void draw_error_panel(ViewerApp& app);
void draw_hover_overlay(ViewerApp& app);
// Over everything: every key and mouse binding (session/bindings.hpp), F1 or ?.
void draw_help_overlay(ViewerApp& app);
// Presentation mode (Tab): the current step's caption in large type and its narration (or the
// lesson beat's title), wrapped at the view's width, along the bottom of the view.
void draw_presentation_caption(ViewerApp& app);

}  // namespace hymesh::viewer
