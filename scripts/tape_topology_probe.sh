#!/usr/bin/env bash
# A probe of what the tape's kinematic tree costs, not part of forcebench: the clamped-clamped
# tape in four kinematic trees, with a capsule pressing
# 3 N at midspan (gravity off), simulated by plain MuJoCo.
#   chain:  one chain from the near clamp's hinge to a far end cap welded to the world on an
#           axial slide (six constraint rows and two degrees of freedom at the far end, where
#           the shipped clamp has two rows and one);
#   mid:    rooted at midspan (slide x, slide z, hinge y to the world), two branches of N/2
#           segments, each ending in a welded end cap (the near one axially fixed);
#   chaint: the chain with the shipped far clamp: a light cap on the clamp's hinge whose angle
#           (a fixed tendon over the hinges) and height (a spatial tendon to an anchor 1 m
#           below) tendon equalities hold;
#   midt:   the midspan tree with such caps at both ends (the near one also held axially).
# All have the same hinge stiffnesses (uniform: EI/l inside, 2EI/l at the clamps) and damping,
# so the same beam; the mass matrix of a midspan tree is two blocks of half the depth. Prints,
# per tree and N, the midspan stiffness against 192EI/L^3 = 512 N/m and the instructions per
# physics step (callgrind) relative to the chain at N = 40. The capsule touches 1 mm off the
# midspan hinge, so the errors are this probe's, not those of the beam table
# (tests/tape_beam_test.cc).
#
# usage: scripts/tape_topology_probe.sh [N ...]   (default: 20 30 40; needs valgrind)
set -euo pipefail
command -v valgrind >/dev/null || { echo "tape_topology_probe: needs valgrind (Debian: valgrind)" >&2; exit 2; }
if [ $# -eq 0 ]; then set -- 20 30 40; fi
ns=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cat >"$work/gen.py" <<'EOF'
import sys
tree, N = sys.argv[1], int(sys.argv[2])
L, EI, h = 0.5, 1.0 / 3.0, 0.0005          # the suite's tape: 0.5 m, EI = 0.333 N m², 1 mm thick
l, m = L / N, 0.0785 / N                    # segment length and mass
beta = 0.10410184546907551 / 53.333333333333336  # hinge damping / hinge stiffness
def hinge(name, k):
    return (f'<joint name="{name}" type="hinge" axis="0 1 0" stiffness="{k}" '
            f'damping="{beta * k}" armature="0.0001"/>')
def seg(i, sign):
    return (f'<geom name="s{i}" type="box" pos="{sign * l / 2} 0 0" size="{l / 2} 0.01 {h}" '
            f'mass="{m}"/>')
def cap(name, x, k, slide):
    s = f'<body name="{name}" pos="{x} 0 0">{hinge("h" + name, k)}'
    if slide:
        s += f'<joint name="x{name}" type="slide" axis="1 0 0"/>'
    return s + f'<geom type="box" mass="1" size="0.015 0.017 0.0065" pos="{0.015 if x > 0 else -0.015} 0 0"/></body>'
def weld(body):
    return f'<weld body1="{body}" solref="0.002 1" solimp="0.999 0.999 0.001"/>'
def branch(first, last, step, sign, end):  # segments first..last, each hung on the one before
    s, close = "", ""
    for k, i in enumerate(range(first, last + step, step)):
        pos = l * sign if (k > 0 or sign > 0) else 0
        s += f'<body name="b{i}" pos="{pos} 0 0">{hinge(f"h{i}", EI / l)}{seg(i, sign)}'
        close += "</body>"
    return s + end + close
tendons, eqs, anchors = [], [], []
def hold(tendon):  # a tendon equality at the length it has in qpos0
    eqs.append(f'<tendon tendon1="{tendon}" polycoef="0 0 0 0 0" solref="0.002 1" '
               f'solimp="0.9999 0.9999 0.001"/>')
def angle(name, joints):  # the sum of these hinge angles: a clamp jaw's angle
    tendons.append(f'<fixed name="{name}">'
                   + "".join(f'<joint joint="{j}" coef="1"/>' for j in joints) + "</fixed>")
    hold(name)
def distance(name, site, x, z):  # from a site to an anchor 1 m away: holds one coordinate
    anchors.append(f'<site name="a{name}" pos="{x} 0 {z}"/>')
    tendons.append(f'<spatial name="{name}"><site site="{site}"/><site site="a{name}"/></spatial>')
    hold(name)
def tcap(name, x, k):  # a light cap on the clamp's hinge, held by tendon equalities
    return (f'<body name="{name}" pos="{x} 0 0">{hinge("h" + name, k)}<site name="t{name}"/>'
            f'<inertial pos="{x / 2} 0 0" mass="{m}" diaginertia="1e-8 1e-8 1e-8"/></body>')
r = N // 2
root = (f'<body name="b{r}" pos="0 0 {-h}"><joint name="rx" type="slide" axis="1 0 0"/>'
        f'<joint name="rz" type="slide" axis="0 0 1"/><joint name="rh" type="hinge" axis="0 1 0"/>'
        f'{seg(r, 1)}')
if tree == "chain":
    body = (f'<body name="b0" pos="{-L / 2} 0 {-h}">{hinge("h0", 2 * EI / l)}{seg(0, 1)}'
            + branch(1, N - 1, 1, 1, cap("far", l, 2 * EI / l, True)) + "</body>")
    eq = weld("far")
elif tree == "mid":
    body = (root + branch(r + 1, N - 1, 1, 1, cap("far", l, 2 * EI / l, True))
            + branch(r - 1, 0, -1, -1, cap("near", -l, 2 * EI / l, False)) + "</body>")
    eq = weld("far") + weld("near")
elif tree == "chaint":
    body = (f'<body name="b0" pos="{-L / 2} 0 {-h}">{hinge("h0", 2 * EI / l)}{seg(0, 1)}'
            + branch(1, N - 1, 1, 1, tcap("far", l, 2 * EI / l)) + "</body>")
    angle("far_angle", [f"h{i}" for i in range(N)] + ["hfar"])
    distance("far_height", "tfar", L / 2, -h - 1)
    eq = ""
else:  # midt
    body = (root + branch(r + 1, N - 1, 1, 1, tcap("far", l, 2 * EI / l))
            + branch(r - 1, 0, -1, -1, tcap("near", -l, 2 * EI / l)) + "</body>")
    angle("far_angle", ["rh"] + [f"h{i}" for i in range(r + 1, N)] + ["hfar"])
    angle("near_angle", ["rh"] + [f"h{i}" for i in range(r)] + ["hnear"])
    distance("far_height", "tfar", L / 2, -h - 1)
    distance("near_height", "tnear", -L / 2, -h - 1)
    distance("near_axial", "tnear", -L / 2 - 1, -h)
    eq = ""
eq += "".join(eqs)
body += "".join(anchors)
pairs = "".join(f'<pair geom1="probe" geom2="s{i}" condim="3" friction="0.3 0.3 0.005 0.0001 0.0001" '
                f'solref="0.002 1" solimp="0.99 0.99 0.001"/>' for i in range(N))
print(f'''<mujoco><option timestep="0.0005" integrator="Euler" gravity="0 0 0"/>
<default><geom contype="0" conaffinity="0"/></default><size nconmax="50" njmax="200"/>
<worldbody>{body}<body name="probe" pos="0.001 0 0.0201"><joint type="slide" axis="0 0 1" damping="5"/>
<geom name="probe" type="capsule" fromto="0 -0.015 0 0 0.015 0" size="0.02" mass="0.3"/></body>
</worldbody><contact>{pairs}</contact><equality>{eq}</equality>
<tendon>{"".join(tendons)}</tendon></mujoco>''')
EOF

cat >"$work/probe.cc" <<'EOF'
// probe MODEL MID_BODY STEPS: presses 3 N (ramped over 1 s) and prints nv, nefc and the stiffness
// at MID_BODY's origin (midspan).
#include <mujoco/mujoco.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
int main(int argc, char** argv) {
  if (argc != 4) return 2;
  char err[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, err, sizeof(err));
  if (!m) { std::fprintf(stderr, "%s\n", err); return 1; }
  mjData* d = mj_makeData(m);
  const int mid = mj_name2id(m, mjOBJ_BODY, argv[2]), probe = mj_name2id(m, mjOBJ_BODY, "probe");
  const int steps = std::atoi(argv[3]);
  mj_forward(m, d);
  const double z0 = d->xpos[3 * mid + 2], force = 3.0;
  for (int k = 0; k < steps; ++k) {
    d->xfrc_applied[6 * probe + 2] = -force * std::min(1.0, k / 2000.0);
    mj_step(m, d);
  }
  std::printf("%d %d %.3f\n", m->nv, d->nefc, force / (z0 - d->xpos[3 * mid + 2]));
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
EOF
g++ -O2 -o "$work/probe" "$work/probe.cc" -lmujoco

# Instructions of one probe run (the difference of two runs leaves the steps alone).
instructions() {
  valgrind --tool=callgrind --callgrind-out-file="$work/cg" "$work/probe" "$@" >/dev/null 2>&1
  callgrind_annotate "$work/cg" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}'
}

steps=3000
echo "| tree | N | nv | nefc | midspan k N/m | error vs 512 | instructions/step | vs chain N=40 |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
ref=""
declare -A rows
for tree in chain mid chaint midt; do
  for n in "${ns[@]}" 40; do
    [ -n "${rows[$tree$n]:-}" ] && continue
    python3 "$work/gen.py" "$tree" "$n" >"$work/$tree$n.xml"
    read -r nv nefc k < <("$work/probe" "$work/$tree$n.xml" "b$((n / 2))" 10000)
    per=$(( ($(instructions "$work/$tree$n.xml" "b$((n / 2))" "$steps") -
             $(instructions "$work/$tree$n.xml" "b$((n / 2))" 0)) / steps ))
    [ "$tree$n" = chain40 ] && ref=$per
    rows[$tree$n]="$tree|$n|$nv|$nefc|$k|$per"
  done
done
for tree in chain mid chaint midt; do
  for n in $(printf '%s\n' "${ns[@]}" 40 | sort -nu); do
    IFS='|' read -r t n nv nefc k per <<<"${rows[$tree$n]}"
    awk -v t="$t" -v n="$n" -v nv="$nv" -v nefc="$nefc" -v k="$k" -v per="$per" -v ref="$ref" \
      'BEGIN { printf "| %s | %d | %d | %d | %.3f | %+.2f %% | %d | %.3f |\n", t, n, nv, nefc, k, 100 * (k / 512 - 1), per, per / ref }'
  done
done
