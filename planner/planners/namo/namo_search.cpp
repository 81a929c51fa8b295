// A* over move sequences with lazy (partial) expansion (namo_search.h).
#include "planners/namo/namo_search.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <tuple>

namespace regrasp::namo {
namespace {

constexpr double kKeyPlaceM = 0.01;  ///< movable places within this are one state (m)
constexpr double kKeyAgentM = 0.25;  ///< agent places within this cell are one state (m)

using Key = std::vector<std::int64_t>;

Key key_of(const State& s) {
  Key k;
  k.reserve(2 * s.p_WM.size() + 2);
  for (const Vec2& p : s.p_WM) {
    k.push_back(std::llround(p.x() / kKeyPlaceM));
    k.push_back(std::llround(p.y() / kKeyPlaceM));
  }
  k.push_back(static_cast<std::int64_t>(std::floor(s.p_WA.x() / kKeyAgentM)));
  k.push_back(static_cast<std::int64_t>(std::floor(s.p_WA.y() / kKeyAgentM)));
  return k;
}

struct Node final {
  State state;
  int parent = -1;
  Move move;
  int g = 0;                  ///< moves from the start
  double carried_m = 0.0;     ///< summed Move::cost_m
  std::vector<int> blocking;  ///< as the parent's facts imply (exact by the model's contract)
};

/// A queue entry: expand node `node` (movable -1) or list the children of `node` moving `movable`.
struct Entry final {
  int f = 0;
  int g = 0;
  double carried_m = 0.0;
  int seq = 0;
  int node = -1;
  int movable = -1;
  /// Lower f first, then deeper, then less carried, then older.
  bool operator>(const Entry& o) const {
    return std::tie(f, o.g, carried_m, seq) > std::tie(o.f, g, o.carried_m, o.seq);
  }
};

}  // namespace

Skeleton search(Model& model, const State& start, const SearchOptions& options) {
  Skeleton out;
  std::vector<Node> nodes;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::map<Key, int> created;  // fewest moves a state was created with
  std::set<Key> expanded;
  int seq = 0;
  nodes.push_back(Node{start, -1, {}, 0, 0.0, {}});
  created.emplace(key_of(start), 0);
  open.push(Entry{0, 0, 0.0, seq++, 0, -1});
  bool bounded = false;
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.movable < 0) {
      if (!expanded.insert(key_of(nodes[static_cast<size_t>(e.node)].state)).second) continue;
      if (out.expansions >= options.max_expansions) {
        bounded = true;
        break;
      }
      ++out.expansions;
      const Facts facts = model.facts(nodes[static_cast<size_t>(e.node)].state);
      Node& n = nodes[static_cast<size_t>(e.node)];
      n.blocking = facts.blocking;
      if (facts.blocking.empty() && facts.target_reached) {
        for (int i = e.node; nodes[static_cast<size_t>(i)].parent >= 0; i = nodes[static_cast<size_t>(i)].parent)
          out.moves.push_back(nodes[static_cast<size_t>(i)].move);
        std::reverse(out.moves.begin(), out.moves.end());
        out.found = true;
        return out;
      }
      if (n.g >= options.max_moves) continue;
      const int h = static_cast<int>(n.blocking.size());
      for (int m : facts.movers) {
        const bool on = std::binary_search(n.blocking.begin(), n.blocking.end(), m);
        open.push(Entry{n.g + 1 + h - (on ? 1 : 0), n.g, n.carried_m, seq++, e.node, m});
      }
      continue;
    }
    if (out.generations >= options.max_generations) {
      bounded = true;
      break;
    }
    ++out.generations;
    const std::vector<Move> moves = model.moves(nodes[static_cast<size_t>(e.node)].state, e.movable);
    for (const Move& mv : moves) {
      const Node& parent = nodes[static_cast<size_t>(e.node)];
      Node child{parent.state, e.node, mv, parent.g + 1, parent.carried_m + mv.cost_m, parent.blocking};
      child.state.p_WM[static_cast<size_t>(mv.movable)] = mv.to;
      child.state.p_WA = mv.p_WA;
      child.blocking.erase(std::remove(child.blocking.begin(), child.blocking.end(), mv.movable), child.blocking.end());
      const auto [it, fresh] = created.emplace(key_of(child.state), child.g);
      if (!fresh) {
        if (it->second <= child.g) continue;
        it->second = child.g;
      }
      const Entry ce{child.g + static_cast<int>(child.blocking.size()), child.g, child.carried_m, seq++,
                     static_cast<int>(nodes.size()), -1};
      nodes.push_back(std::move(child));
      open.push(ce);
    }
  }
  out.why = bounded ? "budget" : "no order";
  return out;
}

}  // namespace regrasp::namo
