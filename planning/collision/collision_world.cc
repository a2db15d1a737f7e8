#include "planning/collision/collision_world.h"

#include <algorithm>
#include <stdexcept>

#include "planning/collision/detail/collision_world_impl.h"
#include "planning/collision/detail/fcl_geometry.h"
#include "planning/collision/detail/narrow_phase.h"
#include "planning/collision/self_collision_filter.h"

#include <fcl/fcl.h>

namespace reachgraph {

using detail::BodyGeometry;
using detail::narrowPhase;
using detail::ObjectTag;
using detail::PosedBody;
using detail::RobotGeometry;
using fcl::CollisionObjectd;

namespace {

// The bound RobotGeometry::reach holds, from the chain's fixed offsets.
std::vector<std::vector<double>> bodyReach(const KinematicChain& chain,
                                           const std::vector<BodyGeometry>& bodies) {
  const auto& joints = chain.joints();
  std::vector<std::vector<double>> reach(bodies.size(), std::vector<double>(joints.size(), 0.0));
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodyGeometry& body = bodies[b];
    body.geometry
        ->computeLocalAABB();  // FCL fills it when an object first wraps the shape; none has yet
    const fcl::AABBd& local = body.geometry->aabb_local;
    const double radius = local.center().norm() + 0.5 * (local.max_ - local.min_).norm();
    // Joint i turns about an axis through frame i + 1's origin; frame f's
    // origin is the offsets of joints i + 1 .. f - 1 away from it.
    double along = body.X_FS.translation().norm() + radius;
    for (int i = body.frame - 1; i >= 0; --i) {
      reach[b][i] = joints[i].type == JointType::kRevolute ? along : 1.0;
      along += joints[i].X_PJ.translation().norm();
    }
  }
  return reach;
}

const ObjectTag* tagOf(CollisionObjectd* a, CollisionObjectd* b, CollisionObjectd** query) {
  if (a->getUserData() != nullptr) {
    *query = b;
    return static_cast<const ObjectTag*>(a->getUserData());
  }
  *query = a;
  return static_cast<const ObjectTag*>(b->getUserData());
}

struct FixedQuery {
  bool collect = false;
  bool hit = false;
  std::vector<int>* hits = nullptr;
};

bool fixedCallback(CollisionObjectd* a, CollisionObjectd* b, void* data) {
  auto* query = static_cast<FixedQuery*>(data);
  CollisionObjectd* body;
  const ObjectTag* tag = tagOf(a, b, &body);
  if (query->collect) {
    for (int seen : *query->hits)
      if (seen == tag->index) return false;
  }
  if (!narrowPhase(body, tag == a->getUserData() ? a : b)) return false;
  query->hit = true;
  if (query->collect) query->hits->push_back(tag->index);
  return !query->collect;  // true stops the traversal
}

// Notes whether a body touches the object being grasped: asked once for the
// hand and once for the rest of the arm, whichever bodies meet it.
void touchGraspObject(RobotContacts* contacts, bool by_hand, const CollisionObjectd* body,
                      const CollisionObjectd* object) {
  bool& flag = by_hand ? contacts->grasp_object_by_hand : contacts->grasp_object_by_arm;
  if (!flag && narrowPhase(body, object)) flag = true;
}

// Whether a posed object, whose world box is `box`, touches any of the
// list's but the one tagged `skip_index`.
bool touchesAny(const detail::BroadPhaseList& list, const CollisionObjectd& object,
                const detail::WorldBox& box, int skip_index = -1) {
  if (!list.around.overlaps(box)) return false;
  for (const detail::BroadPhaseEntry& entry : list.entries)
    if (entry.index != skip_index && entry.box.overlaps(box) && narrowPhase(&object, entry.object))
      return true;
  return false;
}

// The box around every posed body (empty for none).
detail::WorldBox aroundBodies(const std::vector<PosedBody>& posed) {
  detail::WorldBox around;
  for (const PosedBody& body : posed) around.include(body.box);
  return around;
}

// Notes a contact of one posed body with one removable object whose box
// its box overlaps. Returns true when the check may stop.
bool touchRemovable(const RobotCheckOptions& options, RobotContacts* contacts, bool body_is_hand,
                    int skip_object, const CollisionObjectd* body, const CollisionObjectd* object,
                    int index) {
  if (index == skip_object) return false;
  if (options.present && !options.present->contains(index)) return false;
  if (options.forbidden && options.forbidden->contains(index)) return false;  // counted as fixed
  if (index == options.grasp_object) {
    touchGraspObject(contacts, body_is_hand, body, object);
    return false;
  }
  // Hand and arm are told apart: a caller that caches contacts across
  // targets must know which bodies touched each object.
  ObjectSet& seen = body_is_hand ? contacts->removable_by_hand : contacts->removable_by_arm;
  if (seen.contains(index)) return false;
  if (!narrowPhase(body, object)) return false;
  seen.insert(index);
  contacts->removable.insert(index);
  return options.first_removable_ends;  // else the whole set, never the first one found
}

}  // namespace

CollisionWorld::CollisionWorld(const Cell& cell, const std::vector<SceneObject>& objects,
                               const CollisionWorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  for (const RobotModel& model : cell.robots) {
    RobotGeometry geometry;
    geometry.chain = model.chain;
    geometry.X_WB = model.X_WB;
    for (const CollisionBody& body : model.bodies) {
      BodyGeometry made{detail::makeFclGeometry(body.shape), body.frame, body.X_FS, body.is_hand,
                        nullptr};
      made.posed_template = std::make_shared<const CollisionObjectd>(made.geometry);
      geometry.bodies.push_back(std::move(made));
    }
    const std::size_t n = geometry.bodies.size();
    geometry.allowed.assign(n, std::vector<char>(n, 0));
    for (const auto& [i, j] : model.allowed_pairs) {
      geometry.allowed[i][j] = geometry.allowed[j][i] = 1;
    }
    // Pairs proven apart at every joint value cost nothing to skip, and were
    // half the narrow-phase calls of a UR5's self check.
    const auto never_touching = options.self_collision != nullptr
                                    ? options.self_collision->pairsThatNeverTouch(model)
                                    : pairsThatNeverTouch(model);
    for (const auto& [i, j] : never_touching) {
      geometry.allowed[i][j] = geometry.allowed[j][i] = 1;
    }
    geometry.reach = bodyReach(geometry.chain, geometry.bodies);
    impl_->robots.push_back(std::move(geometry));
  }

  // Tags live in vectors sized up front: FCL keeps raw pointers to them.
  std::size_t fixed_count = cell.fixed.size();
  for (const auto& object : objects)
    if (!object.movable) ++fixed_count;
  impl_->fixed_tags.reserve(fixed_count);
  impl_->object_tags.reserve(objects.size());
  auto add_fixed = [&](const SceneObject& object) {
    impl_->fixed_tags.push_back(ObjectTag{true, static_cast<int>(impl_->fixed_ids.size())});
    impl_->fixed_ids.push_back(object.id);
    auto fcl_object =
        std::make_unique<CollisionObjectd>(detail::makeFclGeometry(object.shape), object.X_WO);
    fcl_object->setUserData(&impl_->fixed_tags.back());
    impl_->fixed_objects.push_back(std::move(fcl_object));
  };
  for (const auto& object : cell.fixed) add_fixed(object);
  impl_->object_count = static_cast<int>(objects.size());
  impl_->removable_by_index.assign(objects.size(), nullptr);
  impl_->objects = objects;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    impl_->object_geometry.push_back(detail::makeFclGeometry(objects[i].shape));
    impl_->held_templates.push_back(
        std::make_unique<CollisionObjectd>(impl_->object_geometry.back()));
    impl_->object_tags.push_back(ObjectTag{false, static_cast<int>(i)});
    if (!objects[i].movable) {
      add_fixed(objects[i]);
      continue;
    }
    auto fcl_object =
        std::make_unique<CollisionObjectd>(impl_->object_geometry.back(), objects[i].X_WO);
    fcl_object->setUserData(&impl_->object_tags.back());
    impl_->removable_by_index[i] = fcl_object.get();
    impl_->removable_objects.push_back(std::move(fcl_object));
  }
  for (auto& object : impl_->fixed_objects) {
    impl_->fixed_manager.registerObject(object.get());
    impl_->fixed_entries.add(*object);
  }
  for (auto& object : impl_->removable_objects) impl_->removable_entries.add(*object);
  impl_->fixed_manager.setup();

  if (!options.park_other_robots || cell.robots.size() < 2) return;
  impl_->parked = true;
  std::size_t parked_count = 0;
  for (const RobotGeometry& geometry : impl_->robots) parked_count += geometry.bodies.size();
  impl_->parked_tags.reserve(parked_count);
  std::vector<std::vector<CollisionObjectd*>> at_home(cell.robots.size());
  for (std::size_t o = 0; o < cell.robots.size(); ++o) {
    const RobotGeometry& geometry = impl_->robots[o];
    std::vector<Pose> X_BF;
    geometry.chain.framePoses(cell.robots[o].home, &X_BF);
    const int id = static_cast<int>(impl_->fixed_ids.size());
    impl_->fixed_ids.push_back(cell.robots[o].name + " at home");
    impl_->parked_tags.push_back(ObjectTag{true, id});
    for (const BodyGeometry& body : geometry.bodies) {
      auto fcl_object = std::make_unique<CollisionObjectd>(
          body.geometry, geometry.X_WB * X_BF[body.frame] * body.X_FS);
      fcl_object->computeAABB();
      fcl_object->setUserData(&impl_->parked_tags.back());
      at_home[o].push_back(fcl_object.get());
      impl_->parked_objects.push_back(std::move(fcl_object));
    }
  }
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    auto manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    detail::BroadPhaseList entries;
    for (std::size_t o = 0; o < cell.robots.size(); ++o) {
      if (o == r) continue;
      for (CollisionObjectd* object : at_home[o]) {
        manager->registerObject(object);
        entries.add(*object);
      }
    }
    impl_->parked_entries.push_back(std::move(entries));
    manager->setup();
    impl_->parked_managers.push_back(std::move(manager));
  }
}

bool CollisionWorld::parksOtherRobots() const {
  return impl_->parked;
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

int CollisionWorld::robotCount() const {
  return static_cast<int>(impl_->robots.size());
}
int CollisionWorld::objectCount() const {
  return impl_->object_count;
}
const SceneObject& CollisionWorld::object(int index) const {
  return impl_->objects.at(index);
}
const std::string& CollisionWorld::fixedId(int fixed_index) const {
  return impl_->fixed_ids.at(fixed_index);
}

namespace {

// Whether a posed body touches an object the check must treat as fixed.
bool touchesForbidden(const std::vector<const CollisionObjectd*>& removable_by_index,
                      std::vector<PosedBody>& posed, const RobotCheckOptions& options) {
  for (const int index : options.forbidden->elements()) {
    if (index < 0 || index >= static_cast<int>(removable_by_index.size()) ||
        index == options.grasp_object)
      continue;
    if (options.present && !options.present->contains(index)) continue;
    if (options.held && options.held->object == index) continue;
    const CollisionObjectd* object = removable_by_index[index];
    if (!object) continue;
    for (PosedBody& body : posed) {
      if (body.object.getAABB().overlap(object->getAABB()) && narrowPhase(&body.object, object))
        return true;
    }
  }
  return false;
}

// Whether a posed body touches an object put down at its place; with
// `hits`, every such object touched is listed.
// Objects are copied from `templates` (per request object): constructing
// one from the shared geometry would recompute its local box while other
// threads read it.
CollisionObjectd posedCopy(const std::vector<std::unique_ptr<CollisionObjectd>>& templates,
                           int object, const Pose& X_WO) {
  CollisionObjectd copy(*templates.at(static_cast<std::size_t>(object)));
  copy.setTransform(X_WO);
  copy.computeAABB();
  return copy;
}

bool touchesPlaced(const std::vector<std::unique_ptr<CollisionObjectd>>& templates,
                   std::vector<PosedBody>& posed, const std::vector<PlacedObject>& placed,
                   std::vector<int>* hits) {
  bool touched = false;
  for (const PlacedObject& put : placed) {
    const CollisionObjectd object = posedCopy(templates, put.object, put.X_WO);
    for (PosedBody& body : posed) {
      if (put.hand_may_touch && body.is_hand) continue;
      if (!body.object.getAABB().overlap(object.getAABB()) || !narrowPhase(&body.object, &object))
        continue;
      touched = true;
      if (!hits) return true;
      hits->push_back(put.object);
      break;
    }
  }
  return touched;
}

}  // namespace

bool CollisionWorld::objectFitsAt(int object, const Pose& X_WO,
                                  const std::vector<PlacedObject>& placed) const {
  // A place is a pose resting on something: its shape is tried where it is
  // let go, so that the surface it stands on does not count against it.
  CollisionObjectd shape = posedCopy(impl_->held_templates, object, releasePoseAbove(X_WO));
  const detail::WorldBox box = detail::WorldBox::of(shape);
  // Not itself, where it stood.
  if (touchesAny(impl_->fixed_entries, shape, box) ||
      touchesAny(impl_->removable_entries, shape, box, object))
    return false;
  for (const PlacedObject& put : placed) {
    const CollisionObjectd other = posedCopy(impl_->held_templates, put.object, put.X_WO);
    if (shape.getAABB().overlap(other.getAABB()) && narrowPhase(&shape, &other)) return false;
  }
  return true;
}

RobotContacts CollisionWorld::checkRobot(int robot, const Eigen::VectorXd& q,
                                         const RobotCheckOptions& options) const {
  Impl::PosedCache& cache = impl_->threadCache(robot);
  // Where the check stops at the first fixed contact, each body is placed
  // only when its turn comes.
  const bool places_lazily = options.check_fixed && !options.collect_fixed &&
                             !impl_->alreadyPosed(robot, q, options.held, cache);
  if (places_lazily)
    impl_->poseFrames(robot, q, options.held, &cache);
  else
    impl_->poseBodies(robot, q, options.held, &cache);
  std::vector<PosedBody>& posed = cache.bodies;
  RobotContacts contacts;
  contacts.removable = ObjectSet(impl_->object_count);
  contacts.removable_by_hand = ObjectSet(impl_->object_count);
  contacts.removable_by_arm = ObjectSet(impl_->object_count);

  if (options.collect_fixed) {  // FCL's broad phase, whose order the reports keep
    FixedQuery fixed_query;
    fixed_query.collect = true;
    fixed_query.hits = &contacts.fixed_hits;
    for (std::size_t i = 0; i < posed.size() && options.check_fixed; ++i) {
      impl_->fixed_manager.collide(&posed[i].object, &fixed_query, fixedCallback);
      if (impl_->parked)
        impl_->parked_managers[robot]->collide(&posed[i].object, &fixed_query, fixedCallback);
    }
    contacts.fixed = fixed_query.hit;
  } else {
    for (std::size_t i = 0; i < posed.size() && options.check_fixed && !contacts.fixed; ++i) {
      if (places_lazily) impl_->placeBody(robot, i, &cache);
      const PosedBody& body = posed[i];
      contacts.fixed =
          touchesAny(impl_->fixed_entries, body.object, body.box) ||
          (impl_->parked && touchesAny(impl_->parked_entries[robot], body.object, body.box));
    }
  }
  if (places_lazily && !contacts.fixed)
    cache.all_placed = true;  // the loop went through every body
  if (contacts.fixed && !options.collect_fixed) return contacts;
  if (options.forbidden && touchesForbidden(impl_->removable_by_index, posed, options)) {
    contacts.fixed = true;
    if (!options.collect_fixed) return contacts;
  }
  if (options.placed && !options.placed->empty()) {
    if (places_lazily && !cache.all_placed)  // the fixed check stopped early: place the rest
      impl_->poseBodies(robot, q, options.held, &cache);
    if (touchesPlaced(impl_->held_templates, posed, *options.placed,
                      options.collect_fixed ? &contacts.placed_hits : nullptr)) {
      contacts.fixed = true;
      if (!options.collect_fixed) return contacts;
    }
  }

  if (options.check_self) {
    const RobotGeometry& geometry = impl_->robots[robot];
    const int last_frame = geometry.chain.dof();
    for (std::size_t i = 0; i < posed.size() && !contacts.self; ++i) {
      for (std::size_t j = i + 1; j < posed.size(); ++j) {
        const bool allowed = posed[j].is_held ? (posed[i].is_hand || posed[i].frame == last_frame)
                                              : geometry.allowed[i][j] != 0;
        if (allowed || !posed[i].box.overlaps(posed[j].box)) continue;
        if (narrowPhase(&posed[i].object, &posed[j].object)) {
          contacts.self = true;
          break;
        }
      }
    }
  }

  if (!options.list_removable && !options.held) {  // with a held object, the full scan below
    const CollisionObjectd* target =
        options.grasp_object >= 0 && options.grasp_object < impl_->object_count &&
                (!options.present || options.present->contains(options.grasp_object))
            ? impl_->removable_by_index[options.grasp_object]
            : nullptr;
    if (!target) return contacts;
    for (PosedBody& body : posed) {
      if (body.is_held) continue;
      if (!body.object.getAABB().overlap(target->getAABB())) continue;
      touchGraspObject(&contacts, body.is_hand, &body.object, target);
    }
    return contacts;
  }

  // The same pairs FCL's broad phase would hand over (boxes that overlap
  // or touch); the contacts found are a set, whatever the order.
  const detail::WorldBox around = aroundBodies(posed);
  thread_local std::vector<const detail::BroadPhaseEntry*> near;
  near.clear();
  for (const detail::BroadPhaseEntry& entry : impl_->removable_entries.entries)
    if (entry.box.overlaps(around)) near.push_back(&entry);
  const int skip_object = options.held ? options.held->object : -1;
  for (PosedBody& body : posed) {
    for (const detail::BroadPhaseEntry* entry : near) {
      if (!entry->box.overlaps(body.box)) continue;
      if (touchRemovable(options, &contacts, body.is_hand, skip_object, &body.object, entry->object,
                         entry->index))
        return contacts;
    }
  }
  return contacts;
}

CollisionWorld::RobotBound CollisionWorld::robotBound(int robot, const Eigen::VectorXd& q,
                                                      const std::optional<HeldObject>& held) const {
  Impl::PosedCache& cache = impl_->threadCache(robot);
  impl_->poseBodies(robot, q, held, &cache);
  RobotBound out;
  if (cache.bodies.empty()) return out;
  const detail::WorldBox around = aroundBodies(cache.bodies);
  out.min = around.min;
  out.max = around.max;
  for (const Pose& X_WF : cache.X_WF) {
    const Eigen::Vector3d o = X_WF.translation();
    const Eigen::Vector3d farthest = (out.min - o).cwiseAbs().cwiseMax((out.max - o).cwiseAbs());
    out.reach = std::max(out.reach, farthest.norm());
  }
  return out;
}

bool CollisionWorld::robotsCollide(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                                   const std::optional<HeldObject>& held0,
                                   const std::optional<HeldObject>& held1) const {
  if (robotCount() < 2) return false;
  Impl::PosedCache& first_cache = impl_->threadCache(0);
  Impl::PosedCache& second_cache = impl_->threadCache(1);
  impl_->poseBodies(0, q0, held0, &first_cache);
  impl_->poseBodies(1, q1, held1, &second_cache);
  std::vector<PosedBody>& first = first_cache.bodies;
  std::vector<PosedBody>& second = second_cache.bodies;
  for (PosedBody& a : first) {
    for (PosedBody& b : second) {
      if (a.box.overlaps(b.box) && narrowPhase(&a.object, &b.object)) return true;
    }
  }
  return false;
}

}  // namespace reachgraph
