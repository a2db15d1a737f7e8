#include "planning/motion/roadmap_cache.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <unistd.h>

#include "planning/detail/digest_builder.h"

namespace reachgraph {

namespace {

std::string hex(const Digest256& digest) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::uint8_t byte : digest) {
    out += digits[byte >> 4];
    out += digits[byte & 15];
  }
  return out;
}

}  // namespace

RoadmapCache::RoadmapCache(std::size_t capacity) : capacity_(capacity) {}

std::shared_ptr<const Roadmap> RoadmapCache::get(const Digest256& digest,
                                                 const CollisionWorld& world, int robot,
                                                 const RobotModel& model,
                                                 const RoadmapOptions& options, bool* built) {
  detail::DigestBuilder key;
  key.add(digest);
  key.add(static_cast<double>(options.vertices));
  key.add(static_cast<double>(options.neighbours));
  key.add(options.seed);
  const Digest256 wanted = key.value();
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = recent_.begin(); it != recent_.end(); ++it) {
    if (it->first == wanted) {
      recent_.splice(recent_.begin(), recent_, it);
      if (built) *built = false;
      return recent_.front().second;
    }
  }
  // Built under the lock: two requests for a new cell wait for one build.
  std::shared_ptr<Roadmap> roadmap = load(wanted, model.chain.dof());
  const bool from_disk = roadmap != nullptr;
  if (!roadmap) {
    roadmap = Roadmap::build(world, robot, model, options);
    save(*roadmap, wanted);
  }
  recent_.emplace_front(wanted, roadmap);
  if (recent_.size() > capacity_) recent_.pop_back();
  if (built) *built = !from_disk;
  return roadmap;
}

void RoadmapCache::setDirectory(const std::string& directory) {
  std::lock_guard<std::mutex> lock(mutex_);
  directory_ = directory;
}

std::string RoadmapCache::directory() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return directory_;
}

RoadmapFileStats RoadmapCache::fileStats() const {
  return {loaded_.load(), saved_.load(), refused_.load()};
}

std::size_t RoadmapCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return recent_.size();
}

// Called with the lock held (by get).
std::string RoadmapCache::pathOf(const Digest256& key) const {
  return directory_.empty() ? std::string() : directory_ + "/" + hex(key) + ".roadmap";
}

std::shared_ptr<Roadmap> RoadmapCache::load(const Digest256& key, int dof) {
  const std::string path = pathOf(key);
  if (path.empty()) return nullptr;
  std::ifstream file(path, std::ios::binary);
  if (!file) return nullptr;
  std::ostringstream bytes;
  bytes << file.rdbuf();
  auto roadmap = Roadmap::deserialized(bytes.str(), key, dof);
  if (!roadmap) {
    ++refused_;
    return nullptr;
  }
  ++loaded_;
  return roadmap;
}

// Written whole to a file of its own, then renamed into place: a reader
// never sees half a roadmap, and two writers of one key leave one file.
void RoadmapCache::save(const Roadmap& roadmap, const Digest256& key) {
  const std::string path = pathOf(key);
  if (path.empty()) return;
  std::error_code error;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), error);
  const std::string temporary =
      path + ".tmp" + std::to_string(::getpid()) + "-" +
      std::to_string(std::hash<std::thread::id>()(std::this_thread::get_id()));
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    if (!file) return;
    const std::string bytes = roadmap.serialized(key);
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!file.flush()) {
      std::filesystem::remove(temporary, error);
      return;
    }
  }
  std::filesystem::rename(temporary, path, error);
  if (error)
    std::filesystem::remove(temporary, error);
  else
    ++saved_;
}

}  // namespace reachgraph
