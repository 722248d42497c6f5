#include "plant/mujoco/workpiece.h"

#include <utility>

#include "core/errors.h"

namespace fb {
namespace {

void Insert(std::string* host, const std::string& before_tag, std::size_t at,
            const std::string& text) {
  if (at == std::string::npos)
    throw InputError("cannot merge the workpiece: the arm model has no " + before_tag);
  host->insert(at, text);
}

}  // namespace

std::string MergeFragment(std::string host, const MjcfFragment& f) {
  if (!f.worldbody.empty()) Insert(&host, "</worldbody>", host.find("</worldbody>"), f.worldbody);
  if (!f.defaults.empty()) Insert(&host, "</default>", host.rfind("</default>"), f.defaults);
  const std::pair<const char*, const std::string*> sections[] = {
      {"asset", &f.asset},       {"contact", &f.contact},   {"tendon", &f.tendon},
      {"equality", &f.equality}, {"actuator", &f.actuator}, {"sensor", &f.sensor}};
  for (const auto& [tag, text] : sections) {
    if (text->empty()) continue;
    const std::string close = std::string("</") + tag + ">";
    const std::size_t at = host.find(close);
    if (at != std::string::npos)
      host.insert(at, *text);
    else
      Insert(&host, "</mujoco>", host.rfind("</mujoco>"),
             std::string("  <") + tag + ">\n" + *text + "  " + close + "\n");
  }
  return host;
}

}  // namespace fb
