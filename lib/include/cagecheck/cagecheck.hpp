// Umbrella header of the cagecheck library.
#pragma once

#include <cagecheck/crosscheck.hpp>
#include <cagecheck/decentralized.hpp>
#include <cagecheck/disc_polygon.hpp>
#include <cagecheck/generate.hpp>
#include <cagecheck/rational.hpp>
#include <cagecheck/render.hpp>
#include <cagecheck/report.hpp>
#include <cagecheck/rotation.hpp>
#include <cagecheck/scene.hpp>
#include <cagecheck/scene_io.hpp>
#include <cagecheck/simulate.hpp>
#include <cagecheck/slice.hpp>
#include <cagecheck/slice_drawing.hpp>
#include <cagecheck/verify.hpp>
#include <cagecheck/witness.hpp>
