// Markdown-lite, the text of the lessons' beats: paragraphs separated by blank lines, a paragraph
// whose lines all start with "- " is a list, *emphasis*, **strong**, `code`, and outside code
// the subscripts and superscripts of io/math_text.hpp ("B_{i,p}", "P_0"). Everything else is
// literal text. Read by `hymesh lesson` (HTML) and by the viewer (paragraphs).
#pragma once
#include <string>
#include <vector>

namespace hymesh {

// The paragraphs of a text (lines joined by spaces, list lines kept apart with their "- ").
std::vector<std::string> markdown_lite_paragraphs(const std::string& text);
// Escaped HTML: <p>, <ul>, <em>, <strong>, <code>, <sub>, <sup>.
std::string markdown_lite_to_html(const std::string& text);

}  // namespace hymesh
