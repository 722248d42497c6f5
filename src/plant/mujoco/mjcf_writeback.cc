#include "plant/mujoco/mjcf_writeback.h"

#include <mujoco/mjxmacro.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "plant/mujoco/model_files.h"

namespace fb {
namespace {

std::string Fs(const mjtNum* v, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? " " : "") + MjcfNumber(v[i]);
  return s;
}

struct Attr {
  std::string name;
  std::size_t value_begin, value_end;  // inside the quotes
};

// The attributes of the start tag xml[begin, end).
std::vector<Attr> ParseAttributes(const std::string& xml, std::size_t begin, std::size_t end) {
  std::vector<Attr> out;
  std::size_t i = begin + 1;
  while (i < end && !std::isspace(static_cast<unsigned char>(xml[i])) && xml[i] != '/' &&
         xml[i] != '>')
    ++i;  // the tag name
  while (i < end) {
    while (i < end && std::isspace(static_cast<unsigned char>(xml[i]))) ++i;
    const std::size_t n0 = i;
    while (i < end && xml[i] != '=' && !std::isspace(static_cast<unsigned char>(xml[i])) &&
           xml[i] != '/' && xml[i] != '>')
      ++i;
    if (i == n0) break;
    Attr a;
    a.name = xml.substr(n0, i - n0);
    while (i < end && xml[i] != '"' && xml[i] != '\'') ++i;
    if (i >= end) break;
    const char q = xml[i];
    a.value_begin = ++i;
    while (i < end && xml[i] != q) ++i;
    a.value_end = i++;
    out.push_back(a);
  }
  return out;
}

const char* IntegratorName(int integrator) {
  switch (integrator) {
    case mjINT_EULER:
      return "Euler";
    case mjINT_RK4:
      return "RK4";
    case mjINT_IMPLICIT:
      return "implicit";
  }
  throw std::logic_error("unknown integrator " + std::to_string(integrator));
}

bool Differ(const mjtNum* a, const mjtNum* b, int n) {
  return std::memcmp(a, b, sizeof(mjtNum) * n) != 0;
}

std::string NameOf(const mjModel* m, mjtObj type, int id, const char* what) {
  const char* name = mj_id2name(m, type, id);
  if (!name || !*name)
    throw std::logic_error(std::string("cannot write the model back: ") + what + " " +
                           std::to_string(id) + " has a run-time value but no name");
  return name;
}

// MuJoCo's compiler normalises an <inertial> quat (q / sqrt(Σ q_i²)), and a principal frame it
// computed itself is unit only to rounding, so writing it back as is can move its last bit.
// This finds a quaternion within a few ulps of q whose normalisation is q exactly (the zero
// components stay), or returns q when there is none (the model check then reports it).
std::string PreimageOfNormalize(const mjtNum* q) {
  auto normalized_is_q = [q](const double* c) {
    double n = 0.0;
    for (int i = 0; i < 4; ++i) n += c[i] * c[i];
    n = std::sqrt(n);
    for (int i = 0; i < 4; ++i) {
      const double v = c[i] / n;
      if (std::memcmp(&q[i], &v, sizeof(double)) != 0) return false;
    }
    return true;
  };
  constexpr int kUlps = 3, kSpan = 2 * kUlps + 1;
  double c[4];
  for (int combo = 0; combo < kSpan * kSpan * kSpan * kSpan; ++combo) {
    int code = combo;
    for (int i = 0; i < 4; ++i, code /= kSpan) {
      // 0, +1, -1, +2, ... ulps: the nearest candidates first.
      const int k = code % kSpan, ulps = (k + 1) / 2 * (k % 2 ? 1 : -1);
      c[i] = q[i];
      if (q[i] == 0.0 && ulps != 0) break;
      for (int u = 0; u < std::abs(ulps); ++u) c[i] = std::nextafter(c[i], ulps > 0 ? 2.0 : -2.0);
      if (i == 3 && normalized_is_q(c)) return Fs(c, 4);
    }
  }
  return Fs(q, 4);
}

}  // namespace

bool MjcfText::Find(const std::string& tag, const std::string& name, Tag* t) const {
  std::size_t i = 0;
  while ((i = xml_.find('<', i)) != std::string::npos) {
    if (xml_.compare(i, 4, "<!--") == 0) {
      const std::size_t e = xml_.find("-->", i);
      if (e == std::string::npos) return false;
      i = e + 3;
      continue;
    }
    std::size_t e = i + 1;
    char q = 0;
    for (; e < xml_.size(); ++e) {
      if (q) {
        if (xml_[e] == q) q = 0;
      } else if (xml_[e] == '"' || xml_[e] == '\'') {
        q = xml_[e];
      } else if (xml_[e] == '>') {
        break;
      }
    }
    const std::size_t after = i + 1 + tag.size();
    if (xml_.compare(i + 1, tag.size(), tag) == 0 && after < xml_.size() &&
        (std::isspace(static_cast<unsigned char>(xml_[after])) || xml_[after] == '/' ||
         xml_[after] == '>')) {
      bool match = name.empty();
      for (const Attr& a : ParseAttributes(xml_, i, e))
        if (a.name == "name")
          match = match || xml_.substr(a.value_begin, a.value_end - a.value_begin) == name;
      if (match) {
        t->begin = i;
        t->end = e + 1;
        return true;
      }
    }
    i = e;
  }
  return false;
}

MjcfText::Tag MjcfText::Require(const std::string& tag, const std::string& name) const {
  Tag t;
  if (!Find(tag, name, &t))
    throw std::logic_error("the MJCF has no <" + tag +
                           (name.empty() ? "" : " name=\"" + name + "\"") + ">");
  return t;
}

bool MjcfText::Has(const std::string& tag) const {
  Tag t;
  return Find(tag, "", &t);
}

std::string MjcfText::Attribute(const std::string& tag, const std::string& name,
                                const std::string& attr) const {
  const Tag t = Require(tag, name);
  for (const Attr& a : ParseAttributes(xml_, t.begin, t.end))
    if (a.name == attr) return xml_.substr(a.value_begin, a.value_end - a.value_begin);
  return "";
}

void MjcfText::SetAttribute(const std::string& tag, const std::string& name,
                            const std::string& attr, const std::string& value) {
  const Tag t = Require(tag, name);
  for (const Attr& a : ParseAttributes(xml_, t.begin, t.end))
    if (a.name == attr) {
      xml_.replace(a.value_begin, a.value_end - a.value_begin, value);
      return;
    }
  std::size_t at = t.end - 1;  // the '>'
  if (xml_[at - 1] == '/') --at;
  while (at > t.begin && std::isspace(static_cast<unsigned char>(xml_[at - 1]))) --at;
  xml_.insert(at, " " + attr + "=\"" + value + "\"");
}

void MjcfText::InsertChild(const std::string& tag, const std::string& name,
                           const std::string& child) {
  const Tag t = Require(tag, name);
  // Indent the child two columns deeper than the element's line.
  const std::size_t line = xml_.rfind('\n', t.begin);
  const std::size_t l0 = line == std::string::npos ? 0 : line + 1;
  std::size_t indent = 0;
  while (l0 + indent < t.begin && xml_[l0 + indent] == ' ') ++indent;
  const std::string pad(indent, ' ');
  if (xml_[t.end - 2] == '/') {  // <tag .../> becomes <tag ...>child</tag>
    std::size_t slash = t.end - 2;
    xml_.replace(slash, 2, ">\n" + pad + "  " + child + "\n" + pad + "</" + tag + ">");
  } else {
    xml_.insert(t.end, "\n" + pad + "  " + child);
  }
}

void MjcfText::InsertAfterRoot(const std::string& text) {
  const Tag t = Require("mujoco", "");
  xml_.insert(t.end, "\n" + text);
}

std::string WriteBackMjcf(const std::string& base_xml, const mjModel* b, const mjModel* m) {
  if (FirstModelDifference(b, m).rfind("size ", 0) == 0)
    throw std::logic_error("cannot write the model back: its sizes changed");
  MjcfText x(base_xml);

  if (m->opt.timestep != b->opt.timestep)
    x.SetAttribute("option", "", "timestep", MjcfNumber(m->opt.timestep));
  if (m->opt.integrator != b->opt.integrator)
    x.SetAttribute("option", "", "integrator", IntegratorName(m->opt.integrator));

  bool inertial = false;
  for (int i = 1; i < m->nbody; ++i) {
    if (!Differ(m->body_mass + i, b->body_mass + i, 1) &&
        !Differ(m->body_inertia + 3 * i, b->body_inertia + 3 * i, 3) &&
        !Differ(m->body_ipos + 3 * i, b->body_ipos + 3 * i, 3) &&
        !Differ(m->body_iquat + 4 * i, b->body_iquat + 4 * i, 4))
      continue;
    const std::string name = NameOf(m, mjOBJ_BODY, i, "body");
    x.InsertChild("body", name,
                  "<inertial pos=\"" + Fs(m->body_ipos + 3 * i, 3) + "\" quat=\"" +
                      PreimageOfNormalize(m->body_iquat + 4 * i) + "\" mass=\"" +
                      MjcfNumber(m->body_mass[i]) + "\" diaginertia=\"" +
                      Fs(m->body_inertia + 3 * i, 3) + "\"/>");
    inertial = true;
    // The geoms' own masses, scaled as the body's: for the reader only.
    if (b->body_mass[i] > 0.0) {
      const double scale = m->body_mass[i] / b->body_mass[i];
      for (int g = m->body_geomadr[i]; g < m->body_geomadr[i] + m->body_geomnum[i]; ++g) {
        const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
        if (!gname || !*gname) continue;
        const std::string mass = x.Attribute("geom", gname, "mass");
        if (!mass.empty())
          x.SetAttribute("geom", gname, "mass", MjcfNumber(std::stod(mass) * scale));
      }
    }
  }
  if (inertial) x.SetAttribute("compiler", "", "inertiafromgeom", "auto");

  for (int j = 0; j < m->njnt; ++j) {
    const int dof = m->jnt_dofadr[j];
    int ndof = 0;
    for (int v = 0; v < m->nv; ++v) ndof += m->dof_jntid[v] == j;
    struct {
      const char* attr;
      const mjtNum* now;
      const mjtNum* was;
      int n;
    } fields[] = {{"stiffness", m->jnt_stiffness + j, b->jnt_stiffness + j, 1},
                  {"damping", m->dof_damping + dof, b->dof_damping + dof, ndof},
                  {"frictionloss", m->dof_frictionloss + dof, b->dof_frictionloss + dof, ndof},
                  {"armature", m->dof_armature + dof, b->dof_armature + dof, ndof}};
    for (const auto& f : fields) {
      if (f.n == 0 || !Differ(f.now, f.was, f.n)) continue;
      for (int k = 1; k < f.n; ++k)
        if (f.now[k] != f.now[0])
          throw std::logic_error(std::string("cannot write the model back: joint ") +
                                 std::to_string(j) + " has different " + f.attr + " per dof");
      x.SetAttribute("joint", NameOf(m, mjOBJ_JOINT, j, "joint"), f.attr, MjcfNumber(f.now[0]));
    }
  }

  for (int p = 0; p < m->npair; ++p) {
    struct {
      const char* attr;
      const mjtNum* now;
      const mjtNum* was;
      int n;
    } fields[] = {{"solref", m->pair_solref + mjNREF * p, b->pair_solref + mjNREF * p, mjNREF},
                  {"solimp", m->pair_solimp + mjNIMP * p, b->pair_solimp + mjNIMP * p, mjNIMP},
                  {"friction", m->pair_friction + 5 * p, b->pair_friction + 5 * p, 5},
                  {"margin", m->pair_margin + p, b->pair_margin + p, 1},
                  {"gap", m->pair_gap + p, b->pair_gap + p, 1}};
    for (const auto& f : fields)
      if (Differ(f.now, f.was, f.n))
        x.SetAttribute("pair", NameOf(m, mjOBJ_PAIR, p, "contact pair"), f.attr, Fs(f.now, f.n));
  }
  return x.str();
}

std::string FirstModelDifference(const mjModel* a, const mjModel* b) {
#define X(name) \
  if (a->name != b->name) return std::string("size ") + #name;
  MJMODEL_INTS
#undef X
  auto bits = [](const char* name, const void* x, const void* y, std::size_t n) -> std::string {
    if (n == 0 || std::memcmp(x, y, n) == 0) return "";
    return name;
  };
  std::string d;
  {
    const mjModel* m = a;
    MJMODEL_POINTERS_PREAMBLE(m)
#define X(type, name, nr, nc)                                                              \
  if ((d = bits(#name, a->name, b->name, sizeof(type) * a->nr * (nc))).empty() == false) { \
    for (int i = 0; i < a->nr * (nc); ++i)                                                 \
      if (std::memcmp(a->name + i, b->name + i, sizeof(type)) != 0)                        \
        return d + "[" + std::to_string(i) + "]: " + std::to_string(a->name[i]) + " vs " + \
               std::to_string(b->name[i]);                                                 \
  }
    MJMODEL_POINTERS
#undef X
  }
#define X(type, name) \
  if (std::memcmp(&a->opt.name, &b->opt.name, sizeof(type)) != 0) return "opt." #name;
  MJOPTION_SCALARS
#undef X
#define X(name, n) \
  if (std::memcmp(a->opt.name, b->opt.name, sizeof(mjtNum) * (n)) != 0) return "opt." #name;
  MJOPTION_VECTORS
#undef X
  const mjStatistic &s = a->stat, &t = b->stat;
  if (std::memcmp(&s.meaninertia, &t.meaninertia, sizeof(mjtNum)) != 0) return "stat.meaninertia";
  if (std::memcmp(&s.meanmass, &t.meanmass, sizeof(mjtNum)) != 0) return "stat.meanmass";
  if (std::memcmp(&s.meansize, &t.meansize, sizeof(mjtNum)) != 0) return "stat.meansize";
  if (std::memcmp(&s.extent, &t.extent, sizeof(mjtNum)) != 0) return "stat.extent";
  if (std::memcmp(s.center, t.center, 3 * sizeof(mjtNum)) != 0) return "stat.center";
  return "";
}

}  // namespace fb
