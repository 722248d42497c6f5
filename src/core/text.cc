#include "core/text.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace fb {
namespace {

// Length of the well-formed UTF-8 sequence that starts at s[i], or 0 when it is not one.
std::size_t Utf8Length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong forms
    if (c == 0xED) hi = 0x9F;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  if (b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (b(k) < 0x80 || b(k) > 0xBF) return 0;
  return n;
}

std::string Hex(const char* fmt, unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

// Shortens escaped (one-line, valid UTF-8) text to at most max bytes, eliding the middle.
std::string Elide(std::string s, std::size_t max) {
  if (s.size() <= max) return s;
  static const std::string kDots = "...";
  if (max <= kDots.size()) return kDots.substr(0, max);
  const auto boundary = [&](std::size_t p) {  // back to the start of a UTF-8 sequence
    while (p > 0 && (static_cast<unsigned char>(s[p]) & 0xC0) == 0x80) --p;
    return p;
  };
  const std::size_t keep = max - kDots.size();
  const std::size_t head = boundary(keep - keep / 3);
  std::size_t tail = s.size() - keep / 3;
  while (tail < s.size() && (static_cast<unsigned char>(s[tail]) & 0xC0) == 0x80) ++tail;
  return s.substr(0, head) + kDots + s.substr(tail);
}

}  // namespace

bool IsValidUtf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = Utf8Length(s, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string OneLine(std::string_view s, std::size_t max_bytes) {
  std::string out;
  out.reserve(s.size() < 2 * max_bytes ? s.size() : 2 * max_bytes);
  for (std::size_t i = 0; i < s.size();) {
    // Escaping more than twice the budget is wasted work: the middle is elided anyway. Jump to
    // the tail the elision keeps.
    if (out.size() > 2 * max_bytes && s.size() - i > max_bytes) {
      out += "...";
      i = s.size() - max_bytes;
      while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
    }
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const std::size_t n = Utf8Length(s, i);
    if (n == 0) {
      out += Hex("\\x%02X", c);
      ++i;
      continue;
    }
    if (n == 1) {
      if (c == '\n')
        out += "\\n";
      else if (c == '\r')
        out += "\\r";
      else if (c == '\t')
        out += "\\t";
      else if (c < 0x20 || c == 0x7F)
        out += Hex("\\u%04X", c);
      else
        out += static_cast<char>(c);
    } else if (n == 2 && c == 0xC2 && static_cast<unsigned char>(s[i + 1]) < 0xA0) {
      out += Hex("\\u%04X", static_cast<unsigned char>(s[i + 1]));  // C1 controls
    } else if (n == 3 && c == 0xE2 && static_cast<unsigned char>(s[i + 1]) == 0x80 &&
               (static_cast<unsigned char>(s[i + 2]) == 0xA8 ||
                static_cast<unsigned char>(s[i + 2]) == 0xA9)) {
      out += Hex("\\u%04X", 0x2000u + static_cast<unsigned char>(s[i + 2]) - 0x80u);
    } else {
      out.append(s.data() + i, n);
    }
    i += n;
  }
  return Elide(std::move(out), max_bytes);
}

std::string Quoted(std::string_view s, std::size_t max_bytes) {
  return "\"" + OneLine(s, max_bytes) + "\"";
}

namespace {

// Optimal string alignment distance, case-insensitive.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  const auto lower = [](char c) { return std::tolower(static_cast<unsigned char>(c)); };
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) &&
          lower(a[i - 2]) == lower(b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::string ClosestName(const std::string& word, const std::vector<std::string>& candidates) {
  // Names and keys are short; a long word is no typo of one (and would cost n x m).
  if (word.empty() || word.size() > 200) return "";
  std::string best;
  std::size_t best_d = 0;
  for (const std::string& c : candidates) {
    if (c.empty() || c == word || c.size() > 200) continue;
    const std::size_t d = EditDistance(word, c);
    const std::size_t allowed = std::max<std::size_t>(1, std::max(word.size(), c.size()) / 3);
    if (d <= allowed && (best.empty() || d < best_d)) {
      best = c;
      best_d = d;
    }
  }
  return best;
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string c = ClosestName(word, candidates);
  return c.empty() ? "" : " (did you mean " + c + "?)";
}

std::string NameList(const std::vector<std::string>& names, std::size_t max_names) {
  std::string s;
  const std::size_t shown = names.size() > max_names ? max_names : names.size();
  for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + names[i];
  if (shown < names.size())
    s += (shown ? " and " : "") + std::to_string(names.size() - shown) + " more";
  return s;
}

}  // namespace fb
