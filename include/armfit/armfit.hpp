// Umbrella header of the header-only arm dynamics library (CMake target armfit::dynamics).
#pragma once

#include "armfit/experiment.hpp"
#include "armfit/inertia.hpp"
#include "armfit/joint_limits.hpp"
#include "armfit/model.hpp"
#include "armfit/muscle.hpp"
#include "armfit/parameters.hpp"
#include "armfit/subject.hpp"
