#pragma once
// The engine's net checks, applied to a net of whatever shape it unfolded (the input or an approximation),
// and the policy options the approximation tests run with.
#include <doctest/doctest.h>

#include <cstdint>

#include "approx/policy.h"
#include "mesh/topology.h"
#include "unfold/net_check.h"

namespace flowfold::test {

/// The net is a valid, overlap-free unfolding of the shape it says it unfolded (net.positions).
inline void check_is_net_of_its_shape(const Mesh& mesh, const Topology& topo, const Net& net) {
  Mesh shape = mesh;
  shape.positions = net.positions;
  const NetCheck check = check_net(shape, topo, net);
  if (!check.ok)
    for (const std::string& p : check.problems) MESSAGE(p);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
  CHECK(net.overlaps == 0);
}

/// The main job's route with iteration budgets only, so runs are reproducible whatever the machine's load.
inline UnfoldPolicyOptions by_iterations(std::uint64_t seed, long iterations) {
  UnfoldPolicyOptions o;
  o.tabu.seed = seed;
  o.tabu.time_limit = 0;
  o.tabu.max_iterations = iterations;
  o.approx_time_limit = 0;
  o.step_max_iterations = 500;
  return o;
}

}  // namespace flowfold::test
