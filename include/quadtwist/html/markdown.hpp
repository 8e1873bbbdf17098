// A small Markdown-to-HTML renderer for the reports quadtwist writes itself (report.md,
// comparison.md): headings, paragraphs, lists, pipe tables, fenced code, block quotes, rules,
// and inline code, bold, italics, links and images. Everything else is escaped text.
#pragma once

#include <string>
#include <string_view>

namespace quadtwist::html {

/// `&`, `<`, `>`, `"` and `'` as entities.
std::string escape(std::string_view text);

/// The HTML of a Markdown document (no <html>/<body> wrapper).
std::string markdown_to_html(std::string_view markdown);

}  // namespace quadtwist::html
