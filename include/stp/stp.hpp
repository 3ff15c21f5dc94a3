#pragma once

// Everything an application needs to plan and fly, in one include: no OMPL and no GDAL headers
// come with it. The OMPL pieces for direct OMPL use live under stp/ompl/ and are not included.

#include "stp/Error.hpp"
#include "stp/Heading.hpp"
#include "stp/dubins/DubinsAirplane.hpp"
#include "stp/grid/ElevationGrid.hpp"
#include "stp/grid/SyntheticTerrain.hpp"
#include "stp/grid/TerrainEnvelope.hpp"
#include "stp/io/GeoTiff.hpp"
#include "stp/io/GeodeticTransform.hpp"
#include "stp/io/MissionExport.hpp"
#include "stp/io/PathFile.hpp"
#include "stp/io/SafetyLayerFiles.hpp"
#include "stp/path/FlightPath.hpp"
#include "stp/path/PathSamples.hpp"
#include "stp/planner/SafePlanner.hpp"
#include "stp/safety/MissionWaypoints.hpp"
#include "stp/safety/PathAudit.hpp"
#include "stp/surfaces/SafetyMap.hpp"
#include "stp/tracking/PathTracker.hpp"
#include "stp/version.hpp"
