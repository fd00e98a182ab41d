// Resting scene bodies out of Bullet's world until something comes near.
//
// Bullet keeps a sleeping body in every per-step loop (islands, activation,
// the pair cache, the solver's island sort): with 800 resting cans those
// loops cost 30 us a step, five times the robot's own physics
// (bench_world --benchmark_filter=RestingCans). A free body that is asleep
// and far from everything awake is taken out of the dynamics world and its
// bounds kept in a tree of its own. Before each step every awake body's
// bounds, padded by kWakePad, are looked up there; what they meet goes back
// into the world still asleep, with the dormant bodies it touches (its
// support), and Bullet's own island rule wakes it once an awake body's
// bounds overlap it, as it would have had it stayed. A body goes out only
// when no awake body is within kKeepPad (twice kWakePad), so nothing goes
// in and out step after step. A dormant body is asleep, so its state (pose,
// zero velocities) is what it would be in the world; the queries that read
// bodies directly (bounds, clearance, the state hash) read it the same, and
// bullet_ray_test looks at dormant bodies too. Bodies re-enter Bullet's
// arrays in body order, so runs stay deterministic; a body that left and
// came back sits elsewhere in those arrays than one that never left, so
// the solver's order, and the last bits of a contact, may differ from a
// run without dormancy.
#include <algorithm>

#include "world_impl.h"

namespace sim {
namespace {

constexpr btScalar kWakePad = btScalar(0.1);  // (m): 8 cm a step at 1.2 m/s would take 80 steps
constexpr btScalar kKeepPad = btScalar(0.2);  // (m)

btDbvtVolume padded_bounds(const btRigidBody& body, btScalar pad) {
  btVector3 lo, hi;
  body.getAabb(lo, hi);
  const btVector3 p(pad, pad, pad);
  return btDbvtVolume::FromMM(lo - p, hi + p);
}

struct Collect : btDbvt::ICollide {
  std::vector<std::size_t>* out;
  explicit Collect(std::vector<std::size_t>* o) : out(o) {}
  void Process(const btDbvtNode* leaf) override { out->push_back(reinterpret_cast<std::size_t>(leaf->data)); }
};

}  // namespace

void World::Impl::add_free_body(Body* body) {
  dormancy.free.push_back(body);
  dormancy.index.push_back(bodies.size() - 1);
  dormancy.leaf.push_back(nullptr);
  dormancy.dormant_by_body.resize(bodies.size(), 0);
}

std::vector<btDbvtVolume> World::Impl::awake_bounds(btScalar pad) const {
  std::vector<btDbvtVolume> out;
  const auto& moving = dynamics->getNonStaticRigidBodies();
  for (int i = 0; i < moving.size(); ++i) {
    if (moving[i]->isActive()) out.push_back(padded_bounds(*moving[i], pad));
  }
  return out;
}

void World::Impl::retire_sleeping() {
  std::vector<btDbvtVolume> awake;
  bool awake_known = false;
  for (std::size_t i = 0; i < dormancy.free.size(); ++i) {
    btRigidBody* rigid = dormancy.free[i]->rigid.get();
    if (dormancy.leaf[i] != nullptr || rigid->getActivationState() != ISLAND_SLEEPING) continue;
    if (!awake_known) awake = awake_bounds(kKeepPad), awake_known = true;
    const btDbvtVolume own = padded_bounds(*rigid, 0);
    if (std::any_of(awake.begin(), awake.end(), [&](const btDbvtVolume& a) { return Intersect(a, own); })) continue;
    dynamics->removeRigidBody(rigid);
    dormancy.leaf[i] = dormancy.tree.insert(own, reinterpret_cast<void*>(i));
    dormancy.dormant_by_body[dormancy.index[i]] = 1;
    ++dormancy.count;
  }
}

void World::Impl::bring_back(std::size_t i) {
  dormancy.tree.remove(dormancy.leaf[i]);
  dormancy.leaf[i] = nullptr;
  dormancy.dormant_by_body[dormancy.index[i]] = 0;
  --dormancy.count;
  dynamics->addRigidBody(dormancy.free[i]->rigid.get());  // still asleep: Bullet's islands decide
}

void World::Impl::wake_near_awake() {
  if (dormancy.count == 0) return;
  std::vector<std::size_t> near;
  Collect collect(&near);
  for (const btDbvtVolume& v : awake_bounds(kWakePad)) dormancy.tree.collideTV(dormancy.tree.m_root, v, collect);
  // And what those touch (bounds overlapping, unpadded): a box resting on
  // a dormant one must find its support in the world when it wakes. Cans
  // standing apart do not chain.
  while (!near.empty()) {
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    std::vector<std::size_t> touching;
    Collect more(&touching);
    for (const std::size_t i : near) {
      if (dormancy.leaf[i] == nullptr) continue;  // already back
      bring_back(i);
      if (dormancy.count > 0) dormancy.tree.collideTV(dormancy.tree.m_root, padded_bounds(*dormancy.free[i]->rigid, 0), more);
    }
    near = std::move(touching);
  }
}

void World::Impl::ensure_in_world(const Body* body) {
  for (std::size_t i = 0; i < dormancy.free.size(); ++i) {
    if (dormancy.free[i] == body && dormancy.leaf[i] != nullptr) bring_back(i);
  }
}

bool World::Impl::dormant(std::size_t body_index) const {
  return body_index < dormancy.dormant_by_body.size() && dormancy.dormant_by_body[body_index] != 0;
}

void World::Impl::ray_test_dormant(const btVector3& from, const btVector3& to, btCollisionWorld::RayResultCallback* cb) const {
  if (dormancy.count == 0) return;
  std::vector<std::size_t> crossed;
  Collect collect(&crossed);
  btDbvt::rayTest(dormancy.tree.m_root, from, to, collect);
  std::sort(crossed.begin(), crossed.end());
  btTransform a = btTransform::getIdentity(), b = btTransform::getIdentity();
  a.setOrigin(from);
  b.setOrigin(to);
  for (const std::size_t i : crossed) {
    btRigidBody* rigid = dormancy.free[i]->rigid.get();
    btCollisionWorld::rayTestSingle(a, b, rigid, rigid->getCollisionShape(), rigid->getWorldTransform(), *cb);
  }
}

}  // namespace sim
