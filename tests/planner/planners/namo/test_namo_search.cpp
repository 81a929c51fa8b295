// The NAMO search (planners/namo/namo_search.h) against a brute force over small abstract instances:
// it finds a skeleton iff one exists within max_moves, with the fewest moves, valid in the model.
#include <catch2/catch.hpp>

#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include "planners/namo/namo_search.h"

using namespace regrasp;
using namespace regrasp::namo;

namespace {

/// A small abstract NAMO instance: movable i rests at one of `places` slots (State::p_WM[i].x() is the
/// slot); slot 0 is the start. Random rules: a movable blocks the route in its `on_route` slots; it
/// can be taken hold of unless some movable j sits in a slot that `hides[i]` lists for j; a slot p of
/// i is free unless some j sits in a slot `covers[i][p]` lists; the target is reached unless some j
/// sits in a slot `shuts` lists for j.
struct Toy final : Model {
  int n = 0, places = 0;
  std::vector<std::vector<bool>> on_route;            // [i][slot]
  std::vector<std::vector<std::vector<bool>>> hides;  // [i][j][slot of j]
  std::vector<std::vector<std::vector<std::vector<bool>>>> covers;  // [i][p][j][slot of j]
  std::vector<std::vector<bool>> shuts;               // [j][slot]
  int facts_calls = 0, moves_calls = 0;

  static int slot(const State& s, int i) { return static_cast<int>(std::lround(s.p_WM[static_cast<size_t>(i)].x())); }

  bool movable(const State& s, int i) const {
    for (int j = 0; j < n; ++j)
      if (j != i && hides[i][j][slot(s, j)]) return false;
    return true;
  }
  bool place_free(const State& s, int i, int p) const {
    for (int j = 0; j < n; ++j)
      if (j != i && (slot(s, j) == p || covers[i][p][j][slot(s, j)])) return false;
    return p != slot(s, i) && !on_route[i][p];
  }
  Facts facts(const State& s) override {
    ++facts_calls;
    Facts f;
    f.target_reached = true;
    for (int j = 0; j < n; ++j) {
      if (on_route[j][slot(s, j)]) f.blocking.push_back(j);
      if (shuts[j][slot(s, j)]) f.target_reached = false;
      if (movable(s, j)) f.movers.push_back(j);
    }
    return f;
  }
  std::vector<Move> moves(const State& s, int i) override {
    ++moves_calls;
    std::vector<Move> out;
    for (int p = 0; p < places; ++p)
      if (place_free(s, i, p))
        out.push_back(Move{i, Vec2(p, 0.0), Vec2(p, 1.0), std::abs(p - slot(s, i)) * 1.0});
    return out;
  }
  bool goal(const State& s) const {
    for (int j = 0; j < n; ++j)
      if (on_route[j][slot(s, j)] || shuts[j][slot(s, j)]) return false;
    return true;
  }
};

Toy random_toy(std::mt19937& rng, int n, int places) {
  std::bernoulli_distribution coin(0.5), rare(0.12);
  Toy t;
  t.n = n;
  t.places = places;
  t.on_route.assign(n, std::vector<bool>(places, false));
  t.shuts.assign(n, std::vector<bool>(places, false));
  t.hides.assign(n, std::vector<std::vector<bool>>(n, std::vector<bool>(places, false)));
  t.covers.assign(n, std::vector<std::vector<std::vector<bool>>>(
                         places, std::vector<std::vector<bool>>(n, std::vector<bool>(places, false))));
  for (int i = 0; i < n; ++i) {
    t.on_route[i][0] = coin(rng);
    for (int p = 1; p < places; ++p) t.on_route[i][p] = rare(rng);
    for (int p = 0; p < places; ++p) t.shuts[i][p] = rare(rng);
    for (int j = 0; j < n; ++j)
      for (int p = 0; p < places; ++p) {
        t.hides[i][j][p] = j != i && rare(rng);
        for (int q = 0; q < places; ++q) t.covers[i][q][j][p] = j != i && rare(rng);
      }
  }
  return t;
}

/// Fewest moves to a goal state (breadth-first over every sequence), none if more than `max_moves`.
std::optional<int> brute_force(Toy& t, const State& start, int max_moves) {
  std::map<std::vector<int>, int> seen;
  auto key = [&](const State& s) {
    std::vector<int> k;
    for (int i = 0; i < t.n; ++i) k.push_back(Toy::slot(s, i));
    return k;
  };
  std::deque<std::pair<State, int>> q{{start, 0}};
  seen[key(start)] = 0;
  while (!q.empty()) {
    auto [s, d] = q.front();
    q.pop_front();
    if (t.goal(s)) return d;
    if (d == max_moves) continue;
    for (int i = 0; i < t.n; ++i) {
      if (!t.movable(s, i)) continue;
      for (const Move& m : t.moves(s, i)) {
        State c = s;
        c.p_WM[static_cast<size_t>(i)] = m.to;
        c.p_WA = m.p_WA;
        if (seen.emplace(key(c), d + 1).second) q.emplace_back(c, d + 1);
      }
    }
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("the NAMO search finds the fewest moves whenever a brute force finds any", "[namo]") {
  std::mt19937 rng(29);
  int solvable = 0, several = 0;
  for (int instance = 0; instance < 300; ++instance) {
    const int n = 2 + instance % 3, places = 3 + instance % 2;
    Toy toy = random_toy(rng, n, places);
    const State start{std::vector<Vec2>(static_cast<size_t>(n), Vec2(0.0, 0.0)), Vec2(0.0, 1.0)};
    const int max_moves = 6;
    const std::optional<int> best = brute_force(toy, start, max_moves);
    SearchOptions options;
    options.max_moves = max_moves;
    options.max_expansions = 100000;
    options.max_generations = 100000;
    const Skeleton sk = search(toy, start, options);
    INFO("instance " << instance);
    REQUIRE(sk.found == best.has_value());
    if (!best) {
      CHECK(sk.why == "no order");
      continue;
    }
    ++solvable;
    several += *best >= 2;
    CHECK(static_cast<int>(sk.moves.size()) == *best);
    // The skeleton is valid in the model: each move is a move the model offers at that state.
    State s = start;
    for (const Move& m : sk.moves) {
      REQUIRE(toy.movable(s, m.movable));
      REQUIRE(toy.place_free(s, m.movable, static_cast<int>(std::lround(m.to.x()))));
      s.p_WM[static_cast<size_t>(m.movable)] = m.to;
    }
    CHECK(toy.goal(s));
  }
  CHECK(solvable > 100);  // the instances are not all trivial either way
  CHECK(several > 30);
}

TEST_CASE("the NAMO search stops at its budgets and says so", "[namo]") {
  std::mt19937 rng(7);
  Toy toy = random_toy(rng, 4, 4);
  for (auto& r : toy.on_route) r[0] = true;  // every movable blocks: at least four moves
  for (auto& r : toy.shuts) std::fill(r.begin(), r.end(), false);
  const State start{std::vector<Vec2>(4, Vec2(0.0, 0.0)), Vec2(0.0, 1.0)};
  SearchOptions options;
  options.max_expansions = 2;
  const Skeleton sk = search(toy, start, options);
  CHECK_FALSE(sk.found);
  CHECK(sk.why == "budget");
  CHECK(sk.expansions == 2);
  CHECK(toy.facts_calls == 2);
}

TEST_CASE("the NAMO search is deterministic", "[namo][determinism]") {
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937 a(seed), b(seed);
    Toy ta = random_toy(a, 4, 4), tb = random_toy(b, 4, 4);
    const State start{std::vector<Vec2>(4, Vec2(0.0, 0.0)), Vec2(0.0, 1.0)};
    const Skeleton x = search(ta, start), y = search(tb, start);
    REQUIRE(x.found == y.found);
    REQUIRE(x.moves.size() == y.moves.size());
    for (size_t k = 0; k < x.moves.size(); ++k) {
      CHECK(x.moves[k].movable == y.moves[k].movable);
      CHECK(x.moves[k].to == y.moves[k].to);
    }
  }
}
