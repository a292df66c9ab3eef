#pragma once
// The former header of RrrtAsOmplPlanner (once RetractionRrt), kept for old code.
#pragma message("planning/ompl/retraction_rrt.h is now planning/ompl/rrrt_as_ompl_planner.h")
#include "planning/ompl/rrrt_as_ompl_planner.h"
