# Sourced by the build scripts. A new build folder uses Ninja (ninja-build), which compiles the
# sources of every target at once instead of one library after another; an existing folder keeps
# the generator it was made with. CMAKE_GENERATOR set by the caller wins.
if command -v ninja >/dev/null; then export CMAKE_GENERATOR="${CMAKE_GENERATOR:-Ninja}"; fi
