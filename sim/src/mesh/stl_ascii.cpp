// ASCII STL:
//   solid <name>
//     facet normal nx ny nz
//       outer loop
//         vertex x y z      (three times)
//       endloop
//     endfacet
//   endsolid <name>
// Keywords are matched case-insensitively; several solids may follow each other.
#include <charconv>
#include <cmath>
#include <string_view>

#include "graintwin/core/error.h"
#include "stl_parse.h"

namespace graintwin::sim::detail {

namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool equalsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = a[i] >= 'A' && a[i] <= 'Z' ? char(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;
  }
  return true;
}

struct Token {
  std::string_view text;  // empty at the end of the input
  int line = 0;
  int column = 0;
};

class Tokenizer {
 public:
  Tokenizer(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  Token next() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) advance();
    Token t{{}, line_, column_};
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && !isSpace(text_[pos_])) advance();
    t.text = std::string_view(text_).substr(begin, pos_ - begin);
    return t;
  }

  // The rest of the current line, trimmed (a solid's name).
  std::string restOfLine() {
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') advance();
    std::string_view s = std::string_view(text_).substr(begin, pos_ - begin);
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return std::string(s);
  }

  [[noreturn]] void fail(const Token& at, const std::string& message) const {
    GT_INPUT_ERROR((InputLocation{source_, at.line, at.column, ""}), message);
  }

  void expect(std::string_view keyword) {
    const Token t = next();
    if (!equalsNoCase(t.text, keyword))
      fail(t, "expected '" + std::string(keyword) + "', found " + describe(t));
  }

  double number(const char* what) {
    const Token t = next();
    std::string_view s = t.text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(t, std::string("expected a number (") + what + "), found " + describe(t));
    if (!std::isfinite(value))
      fail(t, std::string("non-finite ") + what + " '" + std::string(t.text) +
                  "': coordinates must be finite numbers");
    return value;
  }

  static std::string describe(const Token& t) {
    if (t.text.empty()) return "the end of the file";
    std::string quoted(1, '\'');
    quoted.append(t.text);
    quoted.push_back('\'');
    return quoted;
  }

 private:
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++pos_;
  }

  const std::string& text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
};

void parseFacet(Tokenizer& in, const Token& facet, StlFacets& out) {
  out.lines.push_back(facet.line);
  in.expect("normal");
  Vec3 n;
  n.x = in.number("normal x");
  n.y = in.number("normal y");
  n.z = in.number("normal z");
  out.stored_normals.push_back(n);
  in.expect("outer");
  in.expect("loop");
  static const char* const kWhat[3][3] = {{"vertex 1 x", "vertex 1 y", "vertex 1 z"},
                                          {"vertex 2 x", "vertex 2 y", "vertex 2 z"},
                                          {"vertex 3 x", "vertex 3 y", "vertex 3 z"}};
  for (int k = 0; k < 3; ++k) {
    in.expect("vertex");
    Vec3 p;
    p.x = in.number(kWhat[k][0]);
    p.y = in.number(kWhat[k][1]);
    p.z = in.number(kWhat[k][2]);
    out.corners.push_back(p);
  }
  in.expect("endloop");
  in.expect("endfacet");
}

// One 'solid' ... 'endsolid' block, after its 'solid' keyword.
void parseSolid(Tokenizer& in, StlFacets& out) {
  const std::string name = in.restOfLine();
  if (out.name.empty()) out.name = name;
  for (;;) {
    const Token t = in.next();
    if (equalsNoCase(t.text, "facet")) {
      parseFacet(in, t, out);
    } else if (equalsNoCase(t.text, "endsolid")) {
      in.restOfLine();
      return;
    } else {
      in.fail(t, "expected 'facet' or 'endsolid', found " + Tokenizer::describe(t));
    }
  }
}

}  // namespace

StlFacets parseAsciiStl(const std::string& text, const std::string& source) {
  StlFacets out;
  Tokenizer in(text, source);
  Token t = in.next();
  if (!equalsNoCase(t.text, "solid"))
    in.fail(t, "expected 'solid', found " + Tokenizer::describe(t));
  while (!t.text.empty()) {
    if (!equalsNoCase(t.text, "solid"))
      in.fail(t, "expected 'solid' or the end of the file, found " + Tokenizer::describe(t));
    parseSolid(in, out);
    t = in.next();
  }
  return out;
}

}  // namespace graintwin::sim::detail
