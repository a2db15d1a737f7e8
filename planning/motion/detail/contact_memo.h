#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <utility>
#include <vector>

#include "planning/collision/collision_world.h"
#include "planning/detail/double_hash.h"
#include "planning/geometry/object_set.h"
#include "planning/motion/path_checks.h"
#include "planning/motion/roadmap.h"
#include "planning/stage_times.h"

#include <Eigen/Core>

namespace reachgraph::detail {

/// What the arm touches along a segment (or at one configuration) with
/// every removable object present and no target. Touching one object never
/// depends on another, so a query's label is this intersected with what is
/// present, the target taken out under its touch rule: each sweep is paid
/// once per planner, not once per question Algorithm 1 asks.
struct Contact {
  bool valid = false;  ///< clear of fixed geometry and of the arm itself
  ObjectSet by_hand;
  ObjectSet by_arm;
};

/// Sweeps memoised for one min_removal planner (one world) and one arm:
/// roadmap vertices and edges by index, any other segment by its two ends
/// and resolution. A sweep given its ends' contacts (a vertex the search
/// already labelled) checks only the samples between them.
class ContactMemo {
 public:
  ContactMemo(const CollisionWorld& world, int robot, const Roadmap& roadmap)
      : world_(world),
        robot_(robot),
        roadmap_(roadmap),
        vertex_known_(roadmap.vertexCount(), 0),
        vertices_(roadmap.vertexCount()) {
    // The roadmap keeps what earlier requests swept of each object; a sweep
    // can be skipped only where every removable object's part is known.
    // Tables taken across a start over of the cache would not agree: then
    // nothing is kept for this memo.
    epoch_ = roadmap.objectContacts().epoch();
    for (int i = 0; i < world.objectCount(); ++i) {
      if (!world.object(i).movable) continue;
      auto contacts = roadmap.objectContacts().contactsOf(world.object(i));
      if (!contacts) {
        shared_ = false;
        continue;
      }
      kept_.push_back({i, std::move(contacts)});
    }
    if (roadmap.objectContacts().epoch() != epoch_) shared_ = false;
  }
  ContactMemo(const ContactMemo&) = delete;
  ContactMemo& operator=(const ContactMemo&) = delete;

  // A roadmap vertex was checked against fixed geometry and the arm itself
  // when sampled: only the removable objects are asked, a third of a check.
  const Contact& roadmapVertex(int v) {
    if (!vertex_known_[v]) {
      const int kept_as = roadmap_.objectContacts().vertexSegment(v);
      if (!assembled(&vertices_[v], kept_as)) {
        vertices_[v] = removableContact(roadmap_.vertex(v));
        keep(vertices_[v], kept_as);
      }
      vertex_known_[v] = 1;
    }
    return vertices_[v];
  }
  // Any other configuration. One proven clear of fixed geometry and of the
  // arm itself (a goal's pre-grasp and grasp) asks only the removable objects.
  const Contact& configuration(const Eigen::VectorXd& q, bool proven_valid = false) {
    if (const Contact* known = knownSegment(q, q, kMotionResolution)) return *known;
    if (!proven_valid) return segment(q, q, kMotionResolution);
    const int kept_as = shared_ ? roadmap_.objectContacts().segment(epoch_, q, q) : -1;
    Contact contact;
    if (!assembled(&contact, kept_as)) {
      contact = removableContact(q);
      keep(contact, kept_as);
    }
    return store(q, q, kMotionResolution, std::move(contact));
  }
  // What configuration(q, /*proven_valid=*/true) will be answered, worked
  // out ahead: the removable objects' contacts at q, given to the roadmap's
  // per-object tables, from which that call then assembles them without a
  // check. It reads only what this memo never changes after it is made, and
  // the tables are shared by every thread, so it may run beside the arm's
  // own question. The checks made (0 or 1).
  long prepareConfiguration(const Eigen::VectorXd& q) const {
    if (!shared_) return 0;
    const int kept_as = roadmap_.objectContacts().segment(epoch_, q, q);
    if (kept_as < 0 || sweptWhole(kept_as)) return 0;
    keep(checkRemovable(q), kept_as);
    return 1;
  }
  const Contact* knownRoadmapEdge(int id) const {
    auto found = edges_.find(id);
    return found == edges_.end() ? nullptr : &found->second;
  }
  // The verdict against fixed geometry goes to the shared roadmap as well.
  const Contact& roadmapEdge(int id, int from, int to) {
    auto found = edges_.find(id);
    if (found != edges_.end()) return found->second;
    // Kept as a segment too, so a dense sweep of the edge adds only its
    // midpoints, and a sweep a shortcut began along it is finished, not redone.
    const Eigen::VectorXd& a = roadmap_.vertex(from);
    const Eigen::VectorXd& b = roadmap_.vertex(to);
    Contact from_kept;
    const int kept_as = roadmap_.objectContacts().edgeSegment(id);
    if (roadmap_.edgeState(id) == Roadmap::EdgeState::kFree &&
        !knownSegment(a, b, kMotionResolution) && assembled(&from_kept, kept_as)) {
      return edges_.emplace(id, store(a, b, kMotionResolution, std::move(from_kept))).first->second;
    }
    // Kept under the edge's own number (a sweep that met fixed geometry
    // stopped there, its objects unknown, and is not kept).
    const Contact& contact =
        segment(a, b, kMotionResolution, &roadmapVertex(from), &roadmapVertex(to), kept_as);
    roadmap_.setEdgeState(id,
                          contact.valid ? Roadmap::EdgeState::kFree : Roadmap::EdgeState::kBlocked);
    return edges_.emplace(id, contact).first->second;
  }
  // A segment swept before (either way: the same configurations), or nullptr.
  const Contact* knownSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              double resolution) const {
    // Not a structured binding: C++17 lets no lambda capture one.
    for (const auto& ends :
         {std::pair<const Eigen::VectorXd*, const Eigen::VectorXd*>{&a, &b}, {&b, &a}}) {
      const Eigen::VectorXd& from = *ends.first;
      const Eigen::VectorXd& to = *ends.second;
      const Segment* found = segments_.find(hash(from, to, resolution), [&](const Segment& entry) {
        return entry.resolution == resolution && entry.a == from && entry.b == to;
      });
      if (found) return &found->contact;
    }
    return nullptr;
  }
  // What the samples of a segment swept in part have touched (either way),
  // or nullptr: a lower bound on its whole sweep, whatever the query.
  const Contact* partialSegment(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    const PartialSweep* partial = findPartial(a, b);
    return partial ? &partial->contact : nullptr;
  }
  // Sweeps a -> b at the search's resolution from b back toward a, a sample
  // at a time, until `settled(sample)` says the caller has learnt enough or
  // the segment ends; a later call resumes where this one stopped (the ends'
  // contacts, given or not, were counted when it began). True when the
  // whole segment is swept, and then memoised as a segment.
  template <class Settled>
  // `from_kept`: the sweep is wanted whole, and may come from what the
  // roadmap keeps. A sweep that may stop early (a shortcut refused at its
  // first outside sample) asks only for a segment named before: in clutter
  // most are new, and naming each cost more than it saved. `kept_name`:
  // the segment's number among what the roadmap keeps when the caller has
  // one (a roadmap edge's own), so that it is not named a second time.
  bool sweepFromEnd(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Contact* at_a,
                    const Contact* at_b, Settled&& settled, bool from_kept = false,
                    int kept_name = -1) {
    if (knownSegment(a, b, kMotionResolution)) return true;
    PartialSweep* partial = findPartial(a, b);
    int kept_as = -1;  // its number among what the roadmap keeps of each object
    // A single configuration is one check, cheaper than the asking (and
    // the grown samples are new with each seed).
    const bool keepable = shared_ && a != b;
    if (!partial && keepable) {
      kept_as = kept_name >= 0 ? kept_name
                : from_kept    ? roadmap_.objectContacts().segment(epoch_, a, b)
                               : roadmap_.objectContacts().namedSegment(epoch_, a, b);
      Contact from_kept;
      if (assembled(&from_kept, kept_as)) {
        store(a, b, kMotionResolution, std::move(from_kept));
        return true;
      }
    }
    if (!partial) {
      std::vector<PartialSweep>& bucket = partials_[hash(a, b, kMotionResolution)];
      const int steps = segmentSteps(a, b, kMotionResolution);
      const Contact nothing{true, ObjectSet(world_.objectCount()), ObjectSet(world_.objectCount())};
      bucket.push_back(PartialSweep{a, b, steps, steps, at_a ? 1 : 0, nothing});
      partial = &bucket.back();
      for (const Contact* end : {at_a, at_b}) {
        if (end) partial->contact = merged(partial->contact, *end);
      }
      if (at_b) --partial->next;
      if (!partial->contact.valid) partial->next = partial->last - 1;
    }
    const RobotCheckOptions everything;  // every object present, no target
    const StageScope stage(Stage::kLabelSweep);
    while (partial->next >= partial->last) {
      const RobotContacts contacts = world_.checkRobot(
          robot_, segmentSample(partial->a, partial->b, partial->next, partial->steps), everything);
      ++checks_;
      --partial->next;
      if (!contacts.valid()) {
        partial->contact.valid = false;
        partial->next = partial->last - 1;
        break;
      }
      partial->contact.by_hand |= contacts.removable_by_hand;
      partial->contact.by_arm |= contacts.removable_by_arm;
      if (settled(Contact{true, contacts.removable_by_hand, contacts.removable_by_arm})) break;
    }
    if (partial->next >= partial->last) return false;
    if (partial->contact.valid && keepable) {
      if (kept_as < 0)
        kept_as = kept_name >= 0
                      ? kept_name
                      : roadmap_.objectContacts().segment(epoch_, partial->a, partial->b);
      keep(partial->contact, kept_as);
    }
    store(partial->a, partial->b, kMotionResolution, std::move(partial->contact));
    const auto bucket = partials_.find(hash(partial->a, partial->b, kMotionResolution));
    bucket->second.erase(bucket->second.begin() + (partial - bucket->second.data()));
    if (bucket->second.empty()) partials_.erase(bucket);
    return true;
  }
  // A segment's sweep at `resolution`. A dense sweep is the search's sweep
  // (made now if new) and the samples halfway between its own: each
  // configuration is checked once. Ends not given are looked up among the
  // configurations checked before.
  // `kept_name`: as sweepFromEnd's, for the search's resolution.
  const Contact& segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                         const Contact* at_a = nullptr, const Contact* at_b = nullptr,
                         int kept_name = -1) {
    static_assert(kDenseResolution * 2 == kMotionResolution,
                  "dense sweeps reuse the search's samples");
    if (const Contact* known = knownSegment(a, b, resolution)) return *known;
    if (!at_a) at_a = knownSegment(a, a, kMotionResolution);
    if (!at_b) at_b = knownSegment(b, b, kMotionResolution);
    if (resolution == kMotionResolution) {  // begun or not, swept to the end
      sweepFromEnd(
          a, b, at_a, at_b, [](const Contact&) { return false; }, /*from_kept=*/true, kept_name);
      return *knownSegment(a, b, resolution);
    }
    Contact contact = segment(a, b, kMotionResolution, at_a, at_b);
    if (contact.valid) {
      // The midpoints are kept per object as a segment of their own: the
      // answer of a later request on the same table is rechecked free.
      const int kept_as = shared_ && a != b
                              ? roadmap_.objectContacts().segment(epoch_, a, b, kMotionResolution)
                              : -1;
      Contact between;
      if (!assembled(&between, kept_as)) {
        const SegmentCheck check =
            checkSegmentMidpoints(world_, robot_, a, b, RobotCheckOptions{},
                                  GraspObjectRule::kUntouchable, kMotionResolution);
        checks_ += check.checks;
        between = Contact{check.valid, check.by_hand, check.by_arm};
        if (between.valid) keep(between, kept_as);
      }
      contact.valid = between.valid;
      contact.by_hand |= between.by_hand;
      contact.by_arm |= between.by_arm;
    }
    return store(a, b, resolution, std::move(contact));
  }
  long checks() const { return checks_; }

  // What a lift touches (every object present; nullopt: it cannot be made),
  // from what the roadmap keeps when every object's part is known, else
  // `check()`, whose answer is kept: the lift depends only on its waypoints,
  // the target it carries and each other object alone.
  template <class Check>
  std::optional<ObjectSet> lift(const std::vector<Eigen::VectorXd>& waypoints, int target,
                                double resolution, Check&& check) {
    ObjectContactCache& kept = roadmap_.objectContacts();
    const int kept_as = shared_ && !waypoints.empty()
                            ? kept.liftSegment(epoch_, waypoints, world_.object(target), resolution)
                            : -1;
    if (kept_as >= 0) {
      if (const std::optional<bool> valid = kept.liftValid(epoch_, kept_as)) {
        if (!*valid) return std::nullopt;
        Contact contact;
        if (assembled(&contact, kept_as)) return contact.by_arm;
      }
    }
    std::optional<ObjectSet> touched = check();
    if (kept_as >= 0) {
      kept.setLiftValid(epoch_, kept_as, touched.has_value());
      if (touched) keep(Contact{true, ObjectSet(world_.objectCount()), *touched}, kept_as);
    }
    return touched;
  }

 private:
  struct Segment {
    Eigen::VectorXd a, b;
    double resolution;
    Contact contact;
  };
  // Segments by the hash of their ends, in open addressing with the hash
  // beside each entry: the search asks about every local edge it meets, most
  // are not there, and a miss now reads one cache line, not a bucket's
  // node, its list and each entry's two vectors.
  class SegmentIndex {
   public:
    template <class Matches>
    const Segment* find(std::uint64_t hash, Matches&& matches) const {
      if (slots_.empty()) return nullptr;
      for (std::size_t i = hash & (slots_.size() - 1);; i = (i + 1) & (slots_.size() - 1)) {
        const Slot& slot = slots_[i];
        if (!slot.segment) return nullptr;
        if (slot.hash == hash && matches(*slot.segment)) return slot.segment;
      }
    }
    void insert(std::uint64_t hash, const Segment* segment) {
      if (2 * (count_ + 1) > slots_.size()) {
        std::vector<Slot> old =
            std::exchange(slots_, std::vector<Slot>(std::max<std::size_t>(64, 2 * slots_.size())));
        for (const Slot& slot : old)  // in slot order: entries of one hash keep their order
          if (slot.segment) place(slot);
      }
      place(Slot{hash, segment});
      ++count_;
    }

   private:
    struct Slot {
      std::uint64_t hash = 0;
      const Segment* segment = nullptr;
    };
    void place(const Slot& slot) {
      std::size_t i = slot.hash & (slots_.size() - 1);
      while (slots_[i].segment) i = (i + 1) & (slots_.size() - 1);
      slots_[i] = slot;
    }
    std::vector<Slot> slots_;
    std::size_t count_ = 0;
  };
  struct PartialSweep {
    Eigen::VectorXd a, b;
    int steps;
    int next;         // the sample to check next, counting down from b's end
    int last;         // the last sample to check: 1 when a's contact was given, else 0
    Contact contact;  // what the samples after `next` (and the given ends) touch
  };

  const PartialSweep* findPartial(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    auto same = [](const PartialSweep& entry, const Eigen::VectorXd& from,
                   const Eigen::VectorXd& to) { return entry.a == from && entry.b == to; };
    return findEitherWay(partials_, a, b, kMotionResolution, same);
  }
  // The entry of `buckets` that `matches` a -> b or b -> a, or nullptr: a
  // segment is the same configurations whichever way it was swept.
  template <class Buckets, class Matches>
  static const typename Buckets::mapped_type::value_type* findEitherWay(const Buckets& buckets,
                                                                        const Eigen::VectorXd& a,
                                                                        const Eigen::VectorXd& b,
                                                                        double resolution,
                                                                        Matches&& matches) {
    for (const auto& [from, to] :
         {std::pair<const Eigen::VectorXd*, const Eigen::VectorXd*>{&a, &b}, {&b, &a}}) {
      const auto bucket = buckets.find(hash(*from, *to, resolution));
      if (bucket == buckets.end()) continue;
      for (const auto& entry : bucket->second)
        if (matches(entry, *from, *to)) return &entry;
    }
    return nullptr;
  }
  PartialSweep* findPartial(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return const_cast<PartialSweep*>(std::as_const(*this).findPartial(a, b));
  }

  // Kept where no later insertion moves it: callers hold a sweep's contact
  // while they ask for the next.
  const Contact& store(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
                       Contact contact) {
    store_.push_back(Segment{a, b, resolution, std::move(contact)});
    segments_.insert(hash(a, b, resolution), &store_.back());
    return store_.back().contact;
  }
  // The contact of a segment from what the roadmap keeps of each object,
  // when every removable object has it (a kept entry is of a whole sweep
  // clear of fixed geometry and of the arm).
  bool assembled(Contact* out, int kept_as) const {
    if (!shared_ || kept_as < 0) return false;
    // Most segments a clutter search asks about are new: find that out
    // before making anything.
    if (!sweptWhole(kept_as)) return false;
    Contact contact{true, ObjectSet(world_.objectCount()), ObjectSet(world_.objectCount())};
    for (const auto& [object, kept] : kept_) {
      const std::uint8_t known = kept->entry(kept_as);
      if (known & ObjectContacts::kByHand) contact.by_hand.insert(object);
      if (known & ObjectContacts::kByArm) contact.by_arm.insert(object);
    }
    *out = std::move(contact);
    countObjectContacts(1, 0);
    return true;
  }
  bool sweptWhole(int kept_as) const {
    for (const auto& entry : kept_)
      if (!(entry.second->entry(kept_as) & ObjectContacts::kSwept)) return false;
    return true;
  }
  // Gives each removable object's part of a whole, valid sweep to the roadmap.
  void keep(const Contact& contact, int kept_as) const {
    if (!shared_ || kept_as < 0) return;
    for (const auto& [object, kept] : kept_) {
      std::uint8_t entry = ObjectContacts::kSwept;
      if (contact.by_hand.contains(object)) entry |= ObjectContacts::kByHand;
      if (contact.by_arm.contains(object)) entry |= ObjectContacts::kByArm;
      kept->setEntry(kept_as, entry);
    }
    countObjectContacts(0, 1);
  }
  static Contact merged(Contact into, const Contact& other) {
    if (!other.valid) return Contact{};
    into.by_hand |= other.by_hand;
    into.by_arm |= other.by_arm;
    return into;
  }
  Contact removableContact(const Eigen::VectorXd& q) {
    const StageScope stage(Stage::kLabelSweep);
    ++checks_;
    return checkRemovable(q);
  }
  Contact checkRemovable(const Eigen::VectorXd& q) const {
    RobotCheckOptions removable_only;
    removable_only.check_fixed = false;
    removable_only.check_self = false;
    const RobotContacts contacts = world_.checkRobot(robot_, q, removable_only);
    return Contact{true, contacts.removable_by_hand, contacts.removable_by_arm};
  }
  // The search asks this for every local edge it meets: a word at a time.
  static std::uint64_t hash(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution) {
    DoubleHash h;
    h.add(a.data(), static_cast<std::size_t>(a.size()));
    h.add(b.data(), static_cast<std::size_t>(b.size()));
    h.add(resolution);
    return h.value();
  }

  const CollisionWorld& world_;
  int robot_;
  const Roadmap& roadmap_;
  std::vector<std::pair<int, std::shared_ptr<ObjectContacts>>> kept_;  // per removable object
  bool shared_ = true;       // every removable object has kept contacts (none is a mesh)
  std::uint64_t epoch_ = 0;  // of the roadmap's contact cache when kept_ was taken
  std::vector<char> vertex_known_;
  std::vector<Contact> vertices_;
  std::unordered_map<int, Contact> edges_;
  std::deque<Segment> store_;
  SegmentIndex segments_;
  std::unordered_map<std::uint64_t, std::vector<PartialSweep>> partials_;
  long checks_ = 0;
};

}  // namespace reachgraph::detail
