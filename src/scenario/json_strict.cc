#include "scenario/json_strict.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "core/errors.h"
#include "core/text.h"

namespace fb {
namespace {

using nlohmann::json;

struct Frame {
  bool is_object = false;
  std::set<std::string> keys;
  std::string key;  // current key (objects)
  long index = -1;  // current element (arrays)
};

// The pointer of the current value; next_element: the value being parsed has not been
// counted yet (its own event never came, as when its number overflowed).
std::string PathOf(const std::string& at, const std::vector<Frame>& frames,
                   bool next_element = false) {
  std::string p = at;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    const long index = f.index + (next_element && i + 1 == frames.size() ? 1 : 0);
    p += "/" + (f.is_object ? PointerToken(f.key) : std::to_string(index));
  }
  return p;
}

std::string LineCol(const std::string& text, size_t byte) {
  size_t line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return std::to_string(line) + ":" + std::to_string(col);
}

InputError At(const std::string& source, const std::string& ptr, const std::string& msg) {
  return ptr.empty() ? InputError(source + ": " + msg) : InputErrorAt(source, ptr, msg);
}

// The quoted token of nlohmann's "number overflow parsing '1e999'".
std::string OverflowToken(const std::string& what) {
  const auto a = what.find('\'');
  const auto b = what.rfind('\'');
  return a != std::string::npos && b > a ? what.substr(a + 1, b - a - 1) : "";
}

// Parses into *out. A syntax error returns false, or throws when throw_on_syntax is set; every
// other error throws. Pointers in messages start with at.
bool Parse(const std::string& text, const std::string& source, const std::string& at,
           bool throw_on_syntax, json* out) {
  std::vector<Frame> frames;
  auto child_starts = [&frames]() {
    if (!frames.empty() && !frames.back().is_object) ++frames.back().index;
  };
  auto open = [&](bool is_object) {
    child_starts();
    if (static_cast<int>(frames.size()) >= kMaxJsonDepth)
      throw At(source, PathOf(at, frames),
               "arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) +
                   " levels; a scenario needs a few");
    frames.push_back(Frame{is_object, {}, "", -1});
  };
  json::parser_callback_t cb = [&](int /*depth*/, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
        open(true);
        break;
      case json::parse_event_t::array_start:
        open(false);
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames.empty()) frames.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw At(source, PathOf(at, frames),
                   "duplicate key " + Quoted(f.key) + " (each key may appear once)");
        break;
      }
      case json::parse_event_t::value:
        child_starts();
        break;
    }
    return true;
  };
  try {
    *out = json::parse(text, cb, /*allow_exceptions=*/true, /*ignore_comments=*/false);
    return true;
  } catch (const json::parse_error& e) {
    if (!throw_on_syntax) return false;
    std::string msg = e.what();
    const auto pos = msg.find("syntax error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw InputError(source + ":" + LineCol(text, e.byte > 0 ? e.byte - 1 : 0) +
                     ": invalid JSON: " + msg);
  } catch (const json::out_of_range& e) {
    // 406: a number beyond the range of a double (1e999, a 400-digit integer).
    throw At(source, PathOf(at, frames, /*next_element=*/true),
             "the number " + OneLine(OverflowToken(e.what()), 40) +
                 " is beyond the range of a double (about 1.8e308)");
  } catch (const json::exception& e) {
    throw At(source, PathOf(at, frames), std::string("invalid JSON: ") + e.what());
  }
}

}  // namespace

std::string PointerToken(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

json ParseStrictJson(const std::string& text, const std::string& source) {
  json j;
  Parse(text, source, "", /*throw_on_syntax=*/true, &j);
  return j;
}

bool TryParseStrictJson(const std::string& text, const std::string& source, json* out,
                        const std::string& at) {
  json j;
  if (!Parse(text, source, at, /*throw_on_syntax=*/false, &j)) return false;
  *out = std::move(j);
  return true;
}

json LoadStrictJsonFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) throw InputError(path + ": cannot open the file (" + ec.message() + ")");
  if (fs::is_directory(st)) throw InputError(path + ": is a folder, not a scenario file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (" + std::strerror(errno) + ")");
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof(buf)) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (static_cast<long>(text.size()) > kMaxJsonFileBytes)
      throw InputError(path + ": larger than " + std::to_string(kMaxJsonFileBytes >> 20) +
                       " MB; a scenario file is a few kB");
  }
  if (in.bad()) throw InputError(path + ": cannot read the file (" + std::strerror(errno) + ")");
  return ParseStrictJson(text, path);
}

std::string DescribeJson(const nlohmann::json& j) {
  using nlohmann::json;
  switch (j.type()) {
    case json::value_t::string:
      return "the string " + Quoted(j.get_ref<const std::string&>(), 40);
    case json::value_t::boolean:
      return std::string("the boolean ") + (j.get<bool>() ? "true" : "false");
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return j.empty() ? "an empty object" : "an object";
    case json::value_t::array:
      return j.empty() ? "an empty array" : "an array";
    case json::value_t::discarded:
      return "nothing";
    default:
      return j.dump();  // a number
  }
}

}  // namespace fb
