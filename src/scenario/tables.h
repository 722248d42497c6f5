// Declarations of every scenario section that is not owned by another module (controllers
// declare theirs in src/control/, the sensor model in src/sensing/).
#pragma once

#include <map>
#include <string>

#include "core/params.h"

namespace fb {

ParamTable PhysicsTable();
ParamTable ControlTable();  // /control, apart from /control/controller
ParamTable TaskTable();
ParamTable MetricsTable();
ParamTable OutputsTable();

// Tables of the typed sections, by "type".
const std::map<std::string, ParamTable>& PlantTables();      // /plant
const std::map<std::string, ParamTable>& WorkpieceTables();  // /workpiece

}  // namespace fb
