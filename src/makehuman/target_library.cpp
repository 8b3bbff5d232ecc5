#include "makehuman/target_library.h"

#include <atomic>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/target_format.h"

namespace mnk::makehuman {

TargetLibrary::TargetLibrary(const std::string& makehuman_dir, const std::vector<std::string>& names,
                             int threads, int64_t vertex_count)
    : dir_(makehuman_dir) {
  if (threads < 1) throw InvalidInputError("TargetLibrary: threads must be >= 1");
  if (vertex_count < kBodyVertexCount || vertex_count > kBaseVertexCount)
    throw InvalidInputError("TargetLibrary: vertex_count " + std::to_string(vertex_count) + " is outside [" +
                            std::to_string(kBodyVertexCount) + ", " + std::to_string(kBaseVertexCount) + "]");
  const std::string base = dir_ + "/base.obj";
  if (!std::filesystem::exists(base))
    throw NotFoundError("MakeHuman base mesh " + base + " does not exist (is --shared right?)");
  io::ReadOptions ro;
  ro.group = "body";
  body_ = io::read_mesh(base, ro);
  if (static_cast<int64_t>(body_.vertex_count()) != kBodyVertexCount)
    throw MeshError(base + ": group 'body' has " + std::to_string(body_.vertex_count()) +
                    " vertices, expected the hm08 body's " + std::to_string(kBodyVertexCount));
  if (vertex_count == kBodyVertexCount) {
    base_ = body_.V;
  } else {
    const TriMesh all = io::read_mesh(base);
    if (static_cast<int64_t>(all.vertex_count()) < vertex_count)
      throw MeshError(base + ": " + std::to_string(all.vertex_count()) + " vertices, fewer than " +
                      std::to_string(vertex_count));
    base_ = all.V.topRows(vertex_count);
    if (base_.topRows(kBodyVertexCount) != body_.V)
      throw MeshError(base + ": the body group is not the file's first vertices");
  }

  for (const auto& n : names) {
    if (ids_.count(n)) throw InvalidInputError("TargetLibrary: target '" + n + "' listed twice");
    ids_.emplace(n, static_cast<int>(names_.size()));
    names_.push_back(n);
  }
  targets_.resize(names_.size());

  // Parsing ~100 MB of text dominates start-up; files are independent, so read them in parallel.
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t k = next++; k < names_.size(); k = next++) {
      try {
        const std::string path = dir_ + "/targets/" + names_[k] + ".target";
        if (!std::filesystem::exists(path))
          throw NotFoundError("MakeHuman target file " + path + " does not exist");
        const io::MorphTarget t = io::read_target(path, kBaseVertexCount);
        Sparse& s = targets_[k];
        for (std::size_t i = 0; i < t.index.size(); ++i) {
          if (t.index[i] >= vertex_count) break;  // indices are increasing
          s.index.push_back(t.index[i]);
          for (int c = 0; c < 3; ++c)
            s.delta.push_back(static_cast<float>(t.delta(static_cast<Eigen::Index>(i), c)));
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = names_.size();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

int TargetLibrary::id(const std::string& name) const {
  const auto it = ids_.find(name);
  if (it == ids_.end()) throw NotFoundError("MakeHuman target '" + name + "' is not loaded");
  return it->second;
}

void TargetLibrary::add_scaled(int id, double w, MatrixX3d& V) const {
  const Sparse& s = targets_.at(static_cast<std::size_t>(id));
  if (V.rows() != base_.rows())
    throw InvalidInputError("add_scaled: V has " + std::to_string(V.rows()) + " rows, expected " +
                            std::to_string(base_.rows()));
  double* v = V.data();
  const float* d = s.delta.data();
  for (std::size_t k = 0; k < s.index.size(); ++k, d += 3) {
    double* p = v + 3 * static_cast<std::size_t>(s.index[k]);
    p[0] += w * d[0];
    p[1] += w * d[1];
    p[2] += w * d[2];
  }
}

}  // namespace mnk::makehuman
