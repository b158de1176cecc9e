#include <doctest/doctest.h>

#include <chrono>
#include <thread>

#include "core/work_clock.h"
#include "mesh/generators.h"
#include "mesh/generators_more.h"
#include "mesh/load.h"
#include "mesh/topology.h"
#include "mesh/validate.h"
#include "unfold/hard_meshes.h"
#include "unfold/initial_tree.h"
#include "unfold/net_check.h"
#include "unfold/net_json.h"
#include "unfold/overlap_index.h"
#include "unfold/placement.h"
#include "unfold/segment.h"
#include "unfold/tabu.h"
#include "support/test_models.h"

using namespace flowfold;

namespace {

std::vector<std::pair<std::string, Mesh>> test_meshes() {
  std::vector<std::pair<std::string, Mesh>> m;
  m.emplace_back("icosphere", make_icosphere(2));
  m.emplace_back("cube", make_cube(2.0));
  m.emplace_back("tetrahedron", make_tetrahedron());
  m.emplace_back("ellipsoid", make_ellipsoid(2, 3.0, 1.0, 0.5));
  m.emplace_back("torus", make_torus(2.0, 0.7, 16, 8));
  m.emplace_back("cylinder", make_open_cylinder(1.0, 3.0, 12, 6));
  m.emplace_back("bumpy", make_bumpy_sphere(2, 0.3, 5.0));
  m.emplace_back("spiky", make_spiky_sphere(2, 0.25, 0.8, 2));
  m.emplace_back("grid", make_grid(5, 4));
  return m;
}

// An open fan of k triangles around the origin whose corner angles there add up to more than 2π (a wavy
// saddle rim). Its dual graph is a cycle, so every spanning tree cuts one spoke and lays all k triangles
// around the centre one after the other: they wrap more than a full turn and must overlap. No net of it is
// overlap-free.
Mesh make_saddle_fan(int k, double wave) {
  Mesh mesh;
  mesh.positions.emplace_back(0.0, 0.0, 0.0);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < k; ++i) {
    const double phi = 2.0 * pi * i / k;
    mesh.positions.emplace_back(std::cos(phi), std::sin(phi), wave * std::sin(3.0 * phi));
  }
  for (int i = 0; i < k; ++i) mesh.add_face(0, 1 + i, 1 + (i + 1) % k);
  return mesh;
}

// The CLI's options with an iteration budget and no clock, so a run repeats exactly.
TabuOptions fast_options_for(long max_iterations) {
  TabuOptions opt = fast_tabu_options();
  opt.time_limit = 0;
  opt.max_iterations = max_iterations;
  return opt;
}

double angle_sum_at_centre(const Mesh& mesh) {
  double sum = 0.0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 a = mesh.corner(f, 1) - mesh.corner(f, 0), b = mesh.corner(f, 2) - mesh.corner(f, 0);
    sum += std::atan2(a.cross(b).norm(), a.dot(b));
  }
  return sum;
}

}  // namespace

TEST_CASE("the stall rule stops Tabu well before the budget on a piece that cannot be solved") {
  const Mesh mesh = make_saddle_fan(40, 1.0);
  REQUIRE(angle_sum_at_centre(mesh) > 2.5 * std::acos(-1.0));  // wraps more than 1¼ turns: always overlaps
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const long budget = 200000;
  long first_iterations = -1;
  for (int repeat = 0; repeat < 2; ++repeat) {
    TabuOptions opt = fast_tabu_options();
    REQUIRE(opt.stall_factor > 0);
    opt.seed = 7;
    // Iterations only, then with a time limit as the CLI runs: the stall rule never reads the clock, so
    // both stop at the same iteration.
    opt.time_limit = repeat == 0 ? 0 : 600;
    opt.max_iterations = budget;
    opt.stall_min_work = 200000;  // a tenth of the default's: this fan places 255 faces an iteration
    const TabuResult r = tabu_unfold(mesh, topo, opt);
    CHECK(r.stalled);
    CHECK_FALSE(r.overlap_free);
    CHECK(r.iterations >= opt.stall_factor * mesh.num_faces());  // not before the stretch was over
    CHECK(r.faces_placed + 20 * r.iterations >= opt.stall_min_work);  // nor before its floor
    CHECK(r.iterations < budget / 10);
    CHECK(r.longest_stall >= opt.stall_factor * mesh.num_faces());
    const NetCheck check = check_net(mesh, topo, r.net);
    CHECK(check.ok);
    CHECK(check.mirrored == 0);
    CHECK(check.max_length_error <= 1e-9);
    CHECK(check.overlaps == r.overlaps);  // the best net's count is exact
    CHECK(r.overlaps > 0);
    if (repeat == 0) first_iterations = r.iterations;
    else CHECK(r.iterations == first_iterations);  // deterministic for a seed, with or without a time limit
  }
}

TEST_CASE("the stall rule never fires on a piece that is being solved, and off means off") {
  const Mesh mesh = make_saddle_fan(40, 1.0);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions off = fast_tabu_options();
  off.stall_factor = 0;
  off.time_limit = 0;
  off.max_iterations = 5000;
  const TabuResult r = tabu_unfold(mesh, topo, off);
  CHECK_FALSE(r.stalled);
  CHECK(r.iterations == off.max_iterations);
  // A solvable mesh: solved with the rule on, never stopped by it.
  const Mesh bumpy = make_bumpy_sphere(2, 0.3, 5.0);
  const Topology bt = build_topology(bumpy.num_vertices(), bumpy.faces);
  TabuOptions on = fast_tabu_options();
  on.time_limit = 0;
  on.max_iterations = 20000;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    on.seed = seed;
    const TabuResult b = tabu_unfold(bumpy, bt, on);
    CHECK(b.overlap_free);
    CHECK_FALSE(b.stalled);
  }
}

namespace {

// 0: the paper's Tabu, 1: the CLI's (fast_tabu_options, edge swaps on these small pieces), 2: the CLI's
// without edge swaps.
TabuOptions variant_options(int variant) {
  if (variant == 0) return TabuOptions{};
  TabuOptions opt = fast_tabu_options();
  opt.swap_moves = variant == 1;
  return opt;
}

}  // namespace

TEST_CASE("every Tabu net is valid, and overlap-free is confirmed by brute force") {
  int solved = 0, runs = 0;
  for (const auto& [name, mesh] : test_meshes()) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    for (int variant = 0; variant < 3; ++variant)
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        TabuOptions opt = variant_options(variant);
        opt.seed = seed;
        opt.time_limit = 0;
        opt.max_iterations = 3000;
        const TabuResult r = tabu_unfold(mesh, topo, opt);
        const NetCheck check = check_net(mesh, topo, r.net);
        INFO(name, " variant ", variant, " seed ", seed, ": ", check.problems.empty() ? "" : check.problems[0]);
        CHECK(check.ok);
        CHECK(check.mirrored == 0);
        CHECK(check.max_length_error <= 1e-9);
        CHECK(check.overlaps == r.overlaps);
        CHECK(r.overlap_free == (check.overlaps == 0));
        CHECK(r.net.pieces.size() == 1);
        if (!r.overlap_free) MESSAGE("unsolved: ", name, " variant ", variant, " seed ", seed, " overlaps ", r.overlaps);
        ++runs;
        solved += r.overlap_free;
      }
  }
  CHECK(solved == runs);  // all of these small meshes are solved well within the budget
}

TEST_CASE("Tabu is deterministic for a seed and an iteration budget") {
  const Mesh mesh = make_spiky_sphere(3, 0.3, 1.0, 7);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  for (int variant = 0; variant < 3; ++variant) {
    TabuOptions opt = variant_options(variant);
    opt.seed = 42;
    opt.time_limit = 0;
    opt.max_iterations = 200;
    const TabuResult a = tabu_unfold(mesh, topo, opt);
    const TabuResult b = tabu_unfold(mesh, topo, opt);
    CHECK(a.iterations == b.iterations);
    CHECK(net_to_json(mesh, a.net) == net_to_json(mesh, b.net));
    const NetCheck check = check_net(mesh, topo, a.net);
    CHECK(check.ok);
  }
}

TEST_CASE("greedy_tree by topology: the sphere grows across the direction, the torus in sweep order") {
  const Mesh two = side_by_side(make_icosphere(2), make_torus(3.0, 1.0, 16, 8), Vec3(5, 0, 0));
  const Topology topo = build_topology(two.num_vertices(), two.faces);
  const int sphere_faces = make_icosphere(2).num_faces();
  Rng rng(5);
  for (int i = 0; i < 5; ++i) {
    const Vec3 d = random_direction(rng);
    const std::vector<int> across = greedy_tree(two, topo, d, GreedyOrder::kAcross);
    const std::vector<int> sweep = greedy_tree(two, topo, d, GreedyOrder::kSweep);
    const std::vector<int> by_topology = greedy_tree(two, topo, d, GreedyOrder::kByTopology);
    bool sphere_differs = false, torus_differs = false;  // so the check below tells the orders apart
    for (int f = 0; f < two.num_faces(); ++f) {
      (f < sphere_faces ? sphere_differs : torus_differs) |= across[f] != sweep[f];
      CHECK(by_topology[f] == (f < sphere_faces ? across[f] : sweep[f]));
    }
    CHECK(sphere_differs);
    CHECK(torus_differs);
  }
}

TEST_CASE("each component is its own piece; Steepest Edge and breadth-first starts are spanning forests") {
  const Mesh two = side_by_side(make_icosphere(1), make_torus(3.0, 1.0, 10, 6), Vec3(5, 0, 0));
  const Topology topo = build_topology(two.num_vertices(), two.faces);
  Rng rng(3);
  for (int i = 0; i < 10; ++i) {
    const Vec3 d = random_direction(rng);
    for (const auto& parent : {steepest_edge_tree(two, topo, d), breadth_first_tree(two, topo),
                               greedy_tree(two, topo, d, GreedyOrder::kAcross), greedy_tree(two, topo, d, GreedyOrder::kSweep),
                               greedy_tree(two, topo, d, GreedyOrder::kByTopology)}) {
      const Net net = make_net(two, topo, parent);
      CHECK(net.pieces.size() == 2);
    }
  }
  TabuOptions opt = fast_tabu_options();
  opt.time_limit = 0;
  opt.max_iterations = 2000;
  const TabuResult r = tabu_unfold(two, topo, opt);
  CHECK(r.net.pieces.size() == 2);
  CHECK(r.overlap_free);
  CHECK(check_net(two, topo, r.net).ok);
}

TEST_CASE("segment_net cuts an overlapping net into overlap-free pieces along its tree") {
  const Mesh mesh = make_spiky_sphere(3, 0.4, 1.5, 3);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  Rng rng(1);
  const Net start = make_net(mesh, topo, steepest_edge_tree(mesh, topo, random_direction(rng)));
  const Net seg = segment_net(mesh, topo, start);
  CHECK(seg.pieces.size() > 1);
  CHECK(seg.overlaps == 0);
  const NetCheck check = check_net(mesh, topo, seg);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
}

TEST_CASE("hard meshes: the hand is a closed genus-0 limb mesh, the plate a closed genus-4 surface") {
  struct Want {
    std::string name;
    Mesh mesh;
    int genus, min_faces, max_faces;
  };
  for (auto& [name, mesh, genus, min_faces, max_faces] :
       {Want{"hand", make_hand(1), 0, 2000, 3000}, Want{"genus4", make_genus4_plate(), 4, 900, 1200}}) {
    INFO(name);
    Mesh m = mesh;
    const MeshReport report = validate_mesh(m);
    CHECK(report.unfoldable());
    CHECK(report.flipped_faces == 0);  // outward as built
    CHECK(report.boundary_edges == 0);
    REQUIRE(report.components.size() == 1);
    CHECK(report.components[0].genus == genus);
    CHECK(mesh.num_faces() >= min_faces);
    CHECK(mesh.num_faces() <= max_faces);
  }
}

TEST_CASE("Tabu's per-piece overlap counts of its best net equal a brute-force count of each piece") {
  // Two spiky spheres side by side, a few iterations: both pieces are left overlapping, by different counts.
  const Mesh mesh = side_by_side(make_spiky_sphere(2, 0.4, 1.5, 3), make_spiky_sphere(2, 0.4, 1.5, 4), Vec3(10, 0, 0));
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  for (const long budget : {1L, 5L, 200L}) {
    CAPTURE(budget);
    TabuOptions options = budget == 1 ? TabuOptions{} : fast_tabu_options();  // the paper's start overlaps most
    options.time_limit = 0;
    options.max_iterations = budget;
    const TabuResult r = tabu_unfold(mesh, topo, options);
    REQUIRE(r.piece_overlaps.size() == r.net.pieces.size());
    int sum = 0;
    for (std::size_t k = 0; k < r.net.pieces.size(); ++k) {
      std::vector<int> piece(mesh.num_faces(), -1);
      for (int f : r.net.pieces[k].faces) piece[f] = 0;
      CHECK(r.piece_overlaps[k] == count_overlaps_brute_force(r.net.corners, piece));
      sum += r.piece_overlaps[k];
    }
    CHECK(sum == r.overlaps);
    if (budget == 1) {
      CHECK(r.piece_overlaps[0] > 0);  // Steepest Edge trees overlap: the counts are not trivially zero
      CHECK(r.piece_overlaps[1] > 0);
    }
  }
}

TEST_CASE("a solved run stops at the iteration that solved it, without a restart there") {
  // The restart rule (restart_factor · faces of the overlapping pieces) reads 0 once nothing overlaps: a
  // restart must not fire then. With the factor this large no other restart can come in the budget.
  for (const auto& [name, mesh] : test_meshes()) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      TabuOptions opt = fast_options_for(3000);
      opt.seed = seed;
      opt.restart_factor = 1e9;
      const TabuResult r = tabu_unfold(mesh, topo, opt);
      CAPTURE(name);
      CAPTURE(seed);
      REQUIRE(r.overlap_free);
      CHECK(r.restarts == 0);
      CHECK(r.iterations < opt.max_iterations);
      if (r.iterations <= 1) continue;  // max_iterations 0 would mean no limit
      opt.max_iterations = r.iterations - 1;
      CHECK_FALSE(tabu_unfold(mesh, topo, opt).overlap_free);
    }
  }
}

TEST_CASE("openscad's tardis: Tabu stops at its first overlap-free net (when FLOWFOLD_TEST_MODELS is set)") {
  // Its solved net, placed afresh from the root, overlaps where faces touched exactly: a restart at 0 overlaps
  // used to rebuild it so and run on to the budget (1.6 s of work reported after 10-30 s).
  const std::string path =
      test::fetched_model("openscad-testing-data/root/usr/share/openscad/testdata/scad/misc/bad-stl-tardis.stl");
  if (path.empty()) {
    MESSAGE("FLOWFOLD_TEST_MODELS not set or without openscad-testing-data: bad-stl-tardis.stl skipped");
    return;
  }
  Mesh mesh = load_mesh(path);
  REQUIRE(validate_mesh(mesh, {}).unfoldable());
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  const TabuOptions opt = fast_options_for(40000);
  const TabuResult r = tabu_unfold(mesh, topo, opt);
  REQUIRE(r.overlap_free);
  CHECK(r.iterations < opt.max_iterations);
  const NetCheck check = check_net(mesh, topo, r.net);
  CHECK(check.ok);
  CHECK(check.overlaps == 0);
  CHECK(check.mirrored == 0);
}

TEST_CASE("neutral_side_limit: a limit no side reaches changes nothing; a small one still gives valid nets") {
  const Mesh mesh = make_spiky_sphere(3, 0.3, 1.0, 7);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions opt = fast_options_for(2000);
  opt.neutral_side_limit = 0;
  const TabuResult off = tabu_unfold(mesh, topo, opt);
  opt.neutral_side_limit = mesh.num_faces();  // no side is larger than the piece
  const TabuResult unreached = tabu_unfold(mesh, topo, opt);
  CHECK(unreached.iterations == off.iterations);
  CHECK(unreached.faces_placed == off.faces_placed);
  CHECK(net_to_json(mesh, unreached.net) == net_to_json(mesh, off.net));
  opt.neutral_side_limit = 4;  // binding on most climbs
  const TabuResult small = tabu_unfold(mesh, topo, opt);
  CHECK(small.faces_placed != off.faces_placed);  // the limit was applied
  const NetCheck check = check_net(mesh, topo, small.net);
  CHECK(check.ok);
  CHECK(check.mirrored == 0);
  CHECK(check.overlaps == small.overlaps);
}

TEST_CASE("alternate_order only acts at restarts, and its nets stay valid") {
  const Mesh mesh = make_spiky_sphere(3, 0.3, 1.0, 7);
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  TabuOptions opt = fast_options_for(2000);
  opt.restart_factor = 0;
  opt.restart_after = 0;
  opt.alternate_order = false;
  const TabuResult fixed = tabu_unfold(mesh, topo, opt);
  opt.alternate_order = true;
  const TabuResult alternating = tabu_unfold(mesh, topo, opt);
  CHECK(alternating.restarts == 0);
  CHECK(alternating.faces_placed == fixed.faces_placed);  // no restart: the same run
  CHECK(net_to_json(mesh, alternating.net) == net_to_json(mesh, fixed.net));
  opt.restart_after = 100;  // restarts well inside the budget
  const TabuResult restarted = tabu_unfold(mesh, topo, opt);
  opt.alternate_order = false;
  const TabuResult restarted_fixed = tabu_unfold(mesh, topo, opt);
  REQUIRE(restarted.restarts > 0);
  CHECK(restarted.faces_placed != restarted_fixed.faces_placed);  // the restarts grew other trees
  for (const TabuResult* r : {&restarted, &restarted_fixed}) {
    const NetCheck check = check_net(mesh, topo, r->net);
    CHECK(check.ok);
    CHECK(check.mirrored == 0);
    CHECK(check.overlaps == r->overlaps);
  }
}

TEST_CASE("first_pass_delta from side_limit_delta up: the same moves as one search") {
  for (const Mesh& mesh : {make_spiky_sphere(3, 0.3, 1.0, 7), make_bumpy_sphere(3, 0.35, 6.0), make_torus(2.0, 0.7, 40, 16)}) {
    const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
    TabuOptions opt = fast_options_for(1500);
    opt.first_pass_delta = -1;
    const TabuResult one = tabu_unfold(mesh, topo, opt);
    for (int delta : {opt.side_limit_delta, opt.side_limit_delta + 3, 1000}) {
      opt.first_pass_delta = delta;
      const TabuResult two = tabu_unfold(mesh, topo, opt);
      INFO("first_pass_delta ", delta);
      CHECK(two.iterations == one.iterations);
      CHECK(two.worsening_added == one.worsening_added);
      CHECK(net_to_json(mesh, two.net) == net_to_json(mesh, one.net));
      // The work differs (cut-off placements, second passes): fewer faces at 20 000 faces, a few % more here.
      if (delta == opt.side_limit_delta) CHECK(two.faces_placed != one.faces_placed);
    }
  }
}

TEST_CASE("a run cut off by its time limit stops at the same iteration however slow the wall clock runs") {
  // time_limit is counted work (core/work_clock.h): a run slowed down (here by a progress callback that
  // sleeps) stops where the fast one does, and gives the same net.
  const Mesh mesh = make_saddle_fan(40, 1.0);  // never overlap-free: only the limit stops it
  const Topology topo = build_topology(mesh.num_vertices(), mesh.faces);
  auto run = [&](bool slowed) {
    TabuOptions opt = fast_tabu_options();
    opt.seed = 3;
    opt.stall_factor = 0;  // no stall rule: the time limit ends the run
    opt.max_iterations = 0;
    opt.time_limit = 0.02;  // about 1 500 iterations of this fan
    if (slowed) opt.progress = [](const std::string&, double, const std::string&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
    };
    const double before = WorkClock::now();
    const TabuResult r = tabu_unfold(mesh, topo, opt);
    CHECK(work_seconds_since(before) >= opt.time_limit);
    return r;
  };
  const TabuResult fast = run(false);
  const TabuResult slow = run(true);
  CHECK(slow.seconds > 0.05);  // slept at least once: a wall-clock limit of 0.02 s would have stopped it there
  CHECK(fast.iterations > 100);
  CHECK(slow.iterations == fast.iterations);
  CHECK(slow.net.parent == fast.net.parent);
  CHECK(slow.overlaps == fast.overlaps);
}
