// The scenario reference in Markdown, printed from the parameter declarations themselves
// (`forcebench list --reference`); docs/reference/scenario.md is its output, checked by a test.
#pragma once

#include <cstdio>

#include "core/params.h"

namespace fb {

void PrintScenarioReference(std::FILE* out);
// "1", "0.004", "\"explicit\"", "true": a default as it would appear in JSON.
std::string DefaultText(const ParamSpec& p);

}  // namespace fb
