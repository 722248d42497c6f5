#include "plant/mujoco/workpiece.h"

#include <utility>

#include "core/errors.h"
#include "plant/mujoco/model_files.h"
#include "plant/mujoco/mujoco_plant.h"

namespace fb {
namespace {

void Insert(std::string* host, const std::string& before_tag, std::size_t at,
            const std::string& text) {
  if (at == std::string::npos)
    throw InputError("cannot merge the workpiece: the model has no " + before_tag);
  host->insert(at, text);
}

}  // namespace

std::string MergeFragment(std::string host, const MjcfFragment& f) {
  if (!f.worldbody.empty()) {
    const std::size_t marker = host.find(kWorkpieceMarker);
    const std::size_t line_end = marker == std::string::npos ? marker : host.find('\n', marker);
    if (line_end != std::string::npos)
      host.insert(line_end + 1, f.worldbody);
    else
      Insert(&host, "</worldbody>", host.find("</worldbody>"), f.worldbody);
  }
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

std::string ModelWithWorkpiece(const std::string& file, const Workpiece& wp) {
  const std::string host = ReadModelFile(file);
  const std::string path = ModelsDir() + "/" + file;
  try {
    return MergeFragment(host, wp.Fragment());
  } catch (const InputError& e) {
    if (std::string(e.what()).rfind(path, 0) == 0) throw;
    throw InputError(path + ": " + e.what());  // the workpiece does not fit this model
  }
}

std::vector<int> SurfaceGeomIds(const mjModel* m, const MjcfFragment& f,
                                const std::string& model_name) {
  std::vector<int> ids;
  for (const std::string& name : f.surface_geoms)
    ids.push_back(RequireId(m, mjOBJ_GEOM, name.c_str(), model_name));
  return ids;
}

}  // namespace fb
