// Markdown → HTML for the reports quadtwist writes (report.md, comparison.md): the subset
// those files use. Block structure first (line by line), then inline spans per block.
#include "quadtwist/html/markdown.hpp"

#include <cctype>
#include <sstream>
#include <vector>

namespace quadtwist::html {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// A link target stays a relative path or an http(s)/mailto/# address; anything else
/// (javascript:, data:) becomes '#'.
std::string safe_url(std::string_view url) {
  const std::string u(trim(url));
  const auto colon = u.find(':');
  const auto slash = u.find('/');
  if (colon != std::string::npos && (slash == std::string::npos || colon < slash)) {
    if (!(u.starts_with("http:") || u.starts_with("https:") || u.starts_with("mailto:")))
      return "#";
  }
  return escape(u);
}

/// Inline spans: `code`, **bold**, *italic* / _italic_, [text](url), ![alt](src).
std::string inline_html(std::string_view s) {
  std::string out;
  std::size_t i = 0;
  bool bold = false, em = false;
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\\' && i + 1 < s.size() && std::ispunct(static_cast<unsigned char>(s[i + 1]))) {
      out += escape(s.substr(i + 1, 1));
      i += 2;
      continue;
    }
    if (c == '`') {
      std::size_t ticks = 0;
      while (i + ticks < s.size() && s[i + ticks] == '`') ++ticks;
      const std::string fence(ticks, '`');
      const auto end = s.find(fence, i + ticks);
      if (end != std::string_view::npos) {
        out += "<code>" + escape(trim(s.substr(i + ticks, end - i - ticks))) + "</code>";
        i = end + ticks;
        continue;
      }
      out += escape(s.substr(i, ticks));
      i += ticks;
      continue;
    }
    const bool image = c == '!' && i + 1 < s.size() && s[i + 1] == '[';
    if (c == '[' || image) {
      const std::size_t open = image ? i + 1 : i;
      const auto close = s.find("](", open);
      const auto end = close == std::string_view::npos ? close : s.find(')', close + 2);
      if (close != std::string_view::npos && end != std::string_view::npos &&
          s.substr(open + 1, close - open - 1).find('[') == std::string_view::npos) {
        const std::string_view text = s.substr(open + 1, close - open - 1);
        const std::string url = safe_url(s.substr(close + 2, end - close - 2));
        if (image) {
          out += "<img src=\"" + url + "\" alt=\"" + escape(text) + "\">";
        } else {
          out += "<a href=\"" + url + "\">" + inline_html(text) + "</a>";
        }
        i = end + 1;
        continue;
      }
    }
    if (c == '*' && i + 1 < s.size() && s[i + 1] == '*') {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      i += 2;
      continue;
    }
    // A single * or _ opens emphasis only at a word start and closes at a word end.
    if (c == '*' || c == '_') {
      const bool prev_alnum = i > 0 && std::isalnum(static_cast<unsigned char>(s[i - 1]));
      const bool next_alnum =
          i + 1 < s.size() && std::isalnum(static_cast<unsigned char>(s[i + 1]));
      if (!em && !prev_alnum && i + 1 < s.size() &&
          !std::isspace(static_cast<unsigned char>(s[i + 1])) &&
          s.find(c, i + 1) != std::string_view::npos) {
        out += "<em>";
        em = true;
        ++i;
        continue;
      }
      if (em && !next_alnum && i > 0 && !std::isspace(static_cast<unsigned char>(s[i - 1]))) {
        out += "</em>";
        em = false;
        ++i;
        continue;
      }
    }
    out += escape(s.substr(i, 1));
    ++i;
  }
  if (em) out += "</em>";
  if (bold) out += "</strong>";
  return out;
}

std::vector<std::string> split_row(std::string_view line) {
  line = trim(line);
  if (line.starts_with('|')) line.remove_prefix(1);
  if (line.ends_with('|') && !line.ends_with("\\|")) line.remove_suffix(1);
  std::vector<std::string> cells;
  std::string cell;
  bool in_code = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
      cell += '|';
      ++i;
      continue;
    }
    if (c == '`') in_code = !in_code;
    if (c == '|' && !in_code) {
      cells.emplace_back(trim(cell));
      cell.clear();
      continue;
    }
    cell += c;
  }
  cells.emplace_back(trim(cell));
  return cells;
}

bool is_separator_row(std::string_view line) {
  line = trim(line);
  if (!line.starts_with('|') && line.find('|') == std::string_view::npos) return false;
  bool dash = false;
  for (char c : line) {
    if (c == '-')
      dash = true;
    else if (c != '|' && c != ':' && c != ' ')
      return false;
  }
  return dash;
}

/// "- item", "* item", "+ item" → unordered; "12. item" → ordered; else 0.
int list_marker(std::string_view line, std::size_t& text_at) {
  const std::string_view t = trim(line);
  const std::size_t indent = line.find_first_not_of(' ');
  if (t.size() >= 2 && (t[0] == '-' || t[0] == '*' || t[0] == '+') && t[1] == ' ') {
    text_at = indent + 2;
    return 1;
  }
  std::size_t d = 0;
  while (d < t.size() && std::isdigit(static_cast<unsigned char>(t[d]))) ++d;
  if (d > 0 && d + 1 < t.size() && (t[d] == '.' || t[d] == ')') && t[d + 1] == ' ') {
    text_at = indent + d + 2;
    return 2;
  }
  return 0;
}

bool is_rule(std::string_view line) {
  const std::string_view t = trim(line);
  if (t.size() < 3) return false;
  const char c = t[0];
  if (c != '-' && c != '*' && c != '_') return false;
  for (char x : t)
    if (x != c && x != ' ') return false;
  return true;
}

}  // namespace

std::string markdown_to_html(std::string_view markdown) {
  std::vector<std::string> lines;
  {
    std::string line;
    std::istringstream in{std::string(markdown)};
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines.push_back(line);
    }
  }
  std::string out;
  std::size_t i = 0;
  const auto blank = [&](std::size_t k) { return trim(lines[k]).empty(); };
  while (i < lines.size()) {
    const std::string_view line = lines[i];
    const std::string_view t = trim(line);
    if (t.empty()) {
      ++i;
      continue;
    }
    if (t.starts_with("```") || t.starts_with("~~~")) {
      const std::string fence(t.substr(0, 3));
      std::string lang(trim(t.substr(3)));
      std::string code;
      ++i;
      while (i < lines.size() && !trim(lines[i]).starts_with(fence)) code += lines[i++] + "\n";
      if (i < lines.size()) ++i;
      out += "<pre><code" +
             (lang.empty() ? std::string() : " class=\"language-" + escape(lang) + "\"") + ">" +
             escape(code) + "</code></pre>\n";
      continue;
    }
    if (t.starts_with('#')) {
      std::size_t level = 0;
      while (level < t.size() && t[level] == '#') ++level;
      if (level <= 6 && (level == t.size() || t[level] == ' ')) {
        std::string_view text = trim(t.substr(level));
        while (text.ends_with('#')) text.remove_suffix(1);
        const std::string h = std::to_string(level);
        out += "<h" + h + ">" + inline_html(trim(text)) + "</h" + h + ">\n";
        ++i;
        continue;
      }
    }
    if (is_rule(line)) {
      out += "<hr>\n";
      ++i;
      continue;
    }
    if (t.find('|') != std::string_view::npos && i + 1 < lines.size() &&
        is_separator_row(lines[i + 1])) {
      const auto head = split_row(line);
      const auto sep = split_row(lines[i + 1]);
      std::vector<std::string> align;
      for (const auto& s : sep) {
        const bool l = s.starts_with(':'), r = s.ends_with(':');
        align.push_back(l && r ? " style=\"text-align:center\""
                        : r    ? " style=\"text-align:right\""
                               : "");
      }
      out += "<table>\n<thead><tr>";
      for (std::size_t c = 0; c < head.size(); ++c)
        out += "<th" + (c < align.size() ? align[c] : "") + ">" + inline_html(head[c]) + "</th>";
      out += "</tr></thead>\n<tbody>\n";
      i += 2;
      while (i < lines.size() && !blank(i) && lines[i].find('|') != std::string::npos) {
        const auto row = split_row(lines[i]);
        out += "<tr>";
        for (std::size_t c = 0; c < head.size(); ++c)
          out += "<td" + (c < align.size() ? align[c] : "") + ">" +
                 (c < row.size() ? inline_html(row[c]) : "") + "</td>";
        out += "</tr>\n";
        ++i;
      }
      out += "</tbody>\n</table>\n";
      continue;
    }
    if (t.starts_with('>')) {
      std::string inner;
      while (i < lines.size() && trim(lines[i]).starts_with('>')) {
        std::string_view q = trim(lines[i]);
        q.remove_prefix(1);
        if (q.starts_with(' ')) q.remove_prefix(1);
        inner += std::string(q) + "\n";
        ++i;
      }
      out += "<blockquote>\n" + markdown_to_html(inner) + "</blockquote>\n";
      continue;
    }
    std::size_t at = 0;
    if (const int kind = list_marker(line, at); kind != 0) {
      const char* tag = kind == 1 ? "ul" : "ol";
      out += std::string("<") + tag + ">\n";
      std::string item(trim(std::string_view(line).substr(at)));
      ++i;
      const auto flush = [&] { out += "<li>" + inline_html(item) + "</li>\n"; };
      while (i < lines.size() && !blank(i)) {
        std::size_t at2 = 0;
        const int k2 = list_marker(lines[i], at2);
        if (k2 == kind && lines[i].find_first_not_of(' ') <= line.find_first_not_of(' ')) {
          flush();
          item = std::string(trim(std::string_view(lines[i]).substr(at2)));
        } else if (k2 != 0 && lines[i].find_first_not_of(' ') <= line.find_first_not_of(' ')) {
          break;
        } else {
          item += " " + std::string(trim(lines[i]));  // continuation (or a nested item, flattened)
        }
        ++i;
      }
      flush();
      out += std::string("</") + tag + ">\n";
      continue;
    }
    // A paragraph: consecutive lines up to a blank line or another block's start.
    std::string para(t);
    ++i;
    while (i < lines.size() && !blank(i)) {
      const std::string_view n = trim(lines[i]);
      std::size_t dummy = 0;
      if (n.starts_with('#') || n.starts_with("```") || n.starts_with('>') ||
          list_marker(lines[i], dummy) != 0 ||
          (n.find('|') != std::string_view::npos && i + 1 < lines.size() &&
           is_separator_row(lines[i + 1])))
        break;
      para += '\n';
      para.append(n);
      ++i;
    }
    out += "<p>" + inline_html(para) + "</p>\n";
  }
  return out;
}

}  // namespace quadtwist::html
