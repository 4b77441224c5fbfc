// lane_math.hpp's functions for one lane, in impact::kernel::scalar: once
// per translation unit (a unity build puts several of the files that want
// them in one).
#pragma once
#define LANE_MATH_NS scalar
#include "elements/lane_math.hpp"
#undef LANE_MATH_NS
