// Everything in one include.
#pragma once

#include "acoga/astar.hpp"
#include "acoga/diagonal_rule.hpp"
#include "acoga/direction.hpp"
#include "acoga/distance_matrix.hpp"
#include "acoga/error.hpp"
#include "acoga/grid.hpp"
#include "acoga/io/movingai.hpp"
#include "acoga/moves.hpp"
#include "acoga/path.hpp"
#include "acoga/problem.hpp"
#include "acoga/version.hpp"
#include "acoga/params.hpp"
#include "acoga/planner.hpp"
#include "acoga/record.hpp"
#include "acoga/result.hpp"
#include "acoga/rng.hpp"
