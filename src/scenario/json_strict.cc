#include "scenario/json_strict.h"

#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "core/errors.h"

namespace fb {
namespace {

using nlohmann::json;

struct Frame {
  bool is_object = false;
  std::set<std::string> keys;
  std::string key;  // current key (objects)
  long index = -1;  // current element (arrays)
};

std::string PathOf(const std::vector<Frame>& frames, size_t upto) {
  std::string p;
  for (size_t i = 0; i < upto; ++i)
    p +=
        "/" + (frames[i].is_object ? PointerToken(frames[i].key) : std::to_string(frames[i].index));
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
  std::vector<Frame> frames;
  auto child_starts = [&frames]() {
    if (!frames.empty() && !frames.back().is_object) ++frames.back().index;
  };
  json::parser_callback_t cb = [&](int /*depth*/, json::parse_event_t ev, json& parsed) {
    switch (ev) {
      case json::parse_event_t::object_start:
        child_starts();
        frames.push_back(Frame{true, {}, "", -1});
        break;
      case json::parse_event_t::array_start:
        child_starts();
        frames.push_back(Frame{false, {}, "", -1});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames.empty()) frames.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& f = frames.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw InputErrorAt(source, PathOf(frames, frames.size()),
                             "duplicate key \"" + f.key + "\" (each key may appear once)");
        break;
      }
      case json::parse_event_t::value:
        child_starts();
        break;
    }
    return true;
  };
  try {
    return json::parse(text, cb, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    std::string msg = e.what();
    const auto pos = msg.find("syntax error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw InputError(source + ":" + LineCol(text, e.byte > 0 ? e.byte - 1 : 0) +
                     ": invalid JSON: " + msg);
  }
}

json LoadStrictJsonFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file (does it exist and is it readable?)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ParseStrictJson(ss.str(), path);
}

}  // namespace fb
