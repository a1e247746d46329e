#pragma once
/// \file
/// The EN 50318 example cut to three spans and a coarse mesh (1 m, contact wire 0.5 m): a real
/// catenary small enough for fast dynamic tests.

#include <string>

#include <gtest/gtest.h>

#include "ancat/io/catenary_config.hpp"
#include "ancat/simulation/shaped_catenary.hpp"

namespace ancat::testing {

/// The shape-found short line (ANCAT_SOURCE_DIR must name the source tree).
inline simulation::ShapedCatenary short_line() {
  const io::CatenaryCase input = io::read_catenary_case(io::ConfigDocument::load(
      std::string(ANCAT_SOURCE_DIR) + "/examples/en50318-2002.toml",
      {"layout.span_count=3", "mesh.element_length_m=1.0", "mesh.contact_element_length_m=0.5"}));
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  EXPECT_TRUE(shaped.shape.converged);
  return shaped;
}

}  // namespace ancat::testing
