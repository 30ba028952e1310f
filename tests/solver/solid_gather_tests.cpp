// The wall and body particles of every rank's share, gathered on every rank through a sum
// (io::gather_solids, the start of a case with bodies on several ranks): three readers on three
// threads, the sum an in-process all-reduce.
#include <catch2/catch.hpp>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <thread>
#include <vector>

#include "solver/io/case_directory.hpp"
#include "solver/physics/particle_kind.hpp"

namespace {

using scree::ParticleType;
using scree::io::Frame;

// MPI_Allreduce(MPI_SUM) among `parties` threads: each call blocks until every party has added
// its values, then each takes the total; a second barrier keeps the next call from starting early.
class ThreadSum {
 public:
  explicit ThreadSum(int parties) : parties_(parties) {}

  void operator()(double* values, std::size_t count) {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::size_t generation = generation_;
    if (total_.size() < count) total_.resize(count, 0.0);
    for (std::size_t i = 0; i < count; ++i) total_[i] += values[i];
    if (++arrived_ == parties_) {
      arrived_ = 0;
      ++generation_;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return generation_ != generation; });
    }
    for (std::size_t i = 0; i < count; ++i) values[i] = total_[i];
    if (++left_ == parties_) {  // the last one out clears the total for the next call
      left_ = 0;
      total_.assign(total_.size(), 0.0);
      ++cleared_;
      changed_.notify_all();
    } else {
      changed_.wait(lock, [&] { return cleared_ == generation_; });
    }
  }

 private:
  int parties_;
  int arrived_ = 0, left_ = 0;
  std::size_t generation_ = 0, cleared_ = 0;
  std::vector<double> total_;
  std::mutex mutex_;
  std::condition_variable changed_;
};

// A share of `count` particles from id `first`: every third a wall, every fifth a body
// particle (body index = id mod 3), the rest fluid; positions with negative and tiny values.
Frame share_of(std::uint32_t first, std::uint32_t count) {
  Frame share;
  share.particle_count = count;
  std::vector<std::uint32_t> ids(count), kinds(count);
  std::vector<double> positions(3 * count);
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::uint32_t id = first + k;
    ids[k] = id;
    kinds[k] = id % 3 == 0   ? scree::make_particle_kind(ParticleType::boundary)
               : id % 5 == 0 ? scree::make_particle_kind(ParticleType::body, id % 3)
                             : scree::make_particle_kind(ParticleType::fluid);
    positions[3 * k] = -0.1 + 1e-3 * id;
    positions[3 * k + 1] = 1e-17 * id;
    positions[3 * k + 2] = 0.1234567890123 * id;
  }
  share.add_field("id", 1, ids);
  share.add_field("kind", 1, kinds);
  share.add_field("position", 3, positions);
  return share;
}

}  // namespace

TEST_CASE("the solids of every share are gathered on every rank, exactly", "[ranks][bodies]") {
  const std::vector<std::uint32_t> firsts = {0, 40, 41};  // the middle share holds one particle
  const std::vector<std::uint32_t> counts = {40, 1, 59};
  ThreadSum sum(3);
  std::vector<Frame> gathered(3);
  std::vector<std::thread> readers;
  for (int r = 0; r < 3; ++r) {
    readers.emplace_back([&, r] {
      gathered[r] =
          scree::io::gather_solids(share_of(firsts[r], counts[r]), r, 3,
                                   [&](double* values, std::size_t n) { sum(values, n); });
    });
  }
  for (std::thread& reader : readers) reader.join();
  // Expected: the non-fluid particles of the shares in rank order.
  std::vector<std::uint32_t> ids, kinds;
  std::vector<double> positions;
  for (int r = 0; r < 3; ++r) {
    const Frame share = share_of(firsts[r], counts[r]);
    const auto share_ids = share.get_field<std::uint32_t>("id", 1);
    const auto share_kinds = share.get_field<std::uint32_t>("kind", 1);
    const auto share_positions = share.get_field<double>("position", 3);
    for (std::size_t k = 0; k < share_ids.size(); ++k) {
      if (scree::is_fluid(share_kinds[k])) continue;
      ids.push_back(share_ids[k]);
      kinds.push_back(share_kinds[k]);
      for (int axis = 0; axis < 3; ++axis) positions.push_back(share_positions[3 * k + axis]);
    }
  }
  REQUIRE(ids.size() > 30);
  for (int r = 0; r < 3; ++r) {
    INFO("rank " << r);
    REQUIRE(gathered[r].particle_count == ids.size());
    CHECK(gathered[r].get_field<std::uint32_t>("id", 1) == ids);
    CHECK(gathered[r].get_field<std::uint32_t>("kind", 1) == kinds);
    CHECK(gathered[r].get_field<double>("position", 3) == positions);  // bit for bit
  }
}
