// The obstacle hinge rows of the trajectory NLPs (obstacle_hinges.h).
#include "nlp/obstacle_hinges.h"

#include <algorithm>
#include <cmath>

#include "nlp/tnlp_base.h"

namespace regrasp::nlp {

std::vector<Contact> hinge_contacts(std::vector<Contact> contacts, double cutoff) {
  std::sort(contacts.begin(), contacts.end(), [](const Contact& a, const Contact& b) { return a.distance < b.distance; });
  std::vector<Contact> out;
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Contact& ct = contacts[i];
    if (cutoff - ct.distance <= 0.0) break;
    // Against every nearer contact, kept or not (a chain of near-parallel normals counts once).
    const bool seen = std::any_of(contacts.begin(), contacts.begin() + static_cast<std::ptrdiff_t>(i),
                                  [&](const Contact& o) { return o.normal.dot(ct.normal) > tnlp::kSameSurface; });
    if (!seen) out.push_back(ct);
  }
  return out;
}

double side_weight(const Vec2& n, int j) {
  if (n.norm() < 0.5) return 1.0;
  static const Vec2 dirs[kMaxSides] = {{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}};
  const double c = n.normalized().dot(dirs[j]);
  if (c >= std::sqrt(0.5)) return 1.0;
  if (c <= 0.0) return 0.0;
  const double w = std::cos(2.0 * (std::acos(c) - 0.25 * M_PI));
  return w * w;
}

Hinges obstacle_hinges(std::vector<Contact> contacts, double cutoff, int sides) {
  Hinges out;
  for (const Contact& ct : hinge_contacts(std::move(contacts), cutoff)) {
    const double gap = cutoff - ct.distance;
    if (sides == 1) {
      Hinge& hg = out[0];
      hg.h += gap * gap;
      hg.dh += -2.0 * gap * ct.normal;
      hg.gn += 2.0 * ct.normal * ct.normal.transpose();
      continue;
    }
    for (int j = 0; j < sides; ++j) {  // per side, the largest weighted hinge
      const double w = side_weight(ct.normal, j);
      Hinge& hg = out[static_cast<size_t>(j)];
      if (w == 0.0 || w * gap * gap <= hg.h) continue;
      hg.h = w * gap * gap;
      hg.dh = -2.0 * w * gap * ct.normal;
      hg.gn = 2.0 * w * ct.normal * ct.normal.transpose();
    }
  }
  return out;
}

}  // namespace regrasp::nlp
