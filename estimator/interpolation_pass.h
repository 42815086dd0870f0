#pragma once
// One pass of the interpolation model over a recording (interpolation_solver.h gives the
// model): the position s_k and its Jacobian d s_k / d theta at chosen sample indices.
//
// The pass is a running sum, so it splits into chunks of a fixed number of samples: the
// velocity at a chunk's start is linear in theta with theta-independent sums (computed
// once), and each chunk's position and Jacobian are sums that add up afterwards. Chunks run
// on all cores (TBB). Their size is fixed, not taken from the thread count, so the numbers
// are the same on every machine and thread count; a recording of one chunk (about 15 min
// at 74 Hz) is summed exactly as a single loop would.
#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "common/frames.h"
#include "estimator/interpolation_solver.h"

namespace navbench::estimator {

using PassJacobian = Eigen::Matrix<double, 3, 9>;  // d s / d theta; a parallel board uses the first 6 columns

class InterpolationPass {
 public:
  static constexpr std::size_t kChunkSamples = std::size_t{1} << 16;

  // centre: the counts the offsets are measured from (theta's q = p (o - centre))
  InterpolationPass(const InterpolationProblem& pb, Integration integration, const Vec3& centre);

  const Vec3& centre() const { return centre_; }
  bool linear() const { return integration_ == Integration::kDouble; }
  int unknowns() const { return pb_.free_board ? 9 : 6; }

  // s and d s / d theta at the sample indices `at` (ascending); path_out gets every s_k.
  // keep_going, if given, is asked as sites complete with the number of sites done so far;
  // when it says no, the pass stops (s_at is then shorter than at).
  void evaluate(const Eigen::VectorXd& theta, const std::vector<std::size_t>& at, std::vector<Vec3>& s_at,
                std::vector<PassJacobian>& j_at, std::vector<Vec3>* path_out = nullptr,
                const std::function<bool(std::size_t)>* keep_going = nullptr) const;

  // The running state of the pass after a sample.
  struct State {
    Vec3 v_n = Vec3::Zero();                                        // velocity (m/s)
    Vec3 s_n = Vec3::Zero();                                        // position (m)
    PassJacobian ds = PassJacobian::Zero();                         // d s / d theta
    Eigen::Matrix<double, 3, 6> dv_pq = Eigen::Matrix<double, 3, 6>::Zero();  // d v / d (p, q)
    Vec3 sum_a = Vec3::Zero();                                      // parallel single: dt sum a~ (counts s)
    double t_s = 0.0;                                               // time since the start (s)
  };

 private:
  struct Chunk {
    std::size_t first = 0, last = 0;        // samples j = first..last (1-based: counts[j - 1])
    std::size_t site_begin = 0, site_end = 0;  // the sites `at` in this chunk
  };

  std::vector<Chunk> chunks_for(const std::vector<std::size_t>& at) const;
  Mat3 R_nb(std::size_t j) const;  // the attitude of sample j (1-based); identity on a parallel board
  // samples first..last from st; the state after each sample k = at[site] is written to
  // s_at / j_at (site advancing), and every s_k to path (when given). False: keep_going
  // said stop.
  bool run(const Eigen::VectorXd& theta, const Chunk& chunk, State& st, std::vector<Vec3>& s_at,
           std::vector<PassJacobian>& j_at, const std::vector<std::size_t>& at, std::vector<Vec3>* path,
           std::size_t& site, const std::function<bool(std::size_t)>* keep_going) const;
  void compute_chunk_starts() const;
  // the state before chunk c > 0 at theta: its velocity, position and Jacobian zero
  State start_of(std::size_t c, const Eigen::VectorXd& theta) const;
  // the chunks in waves on all cores, from `first` (the state before chunk 0, whose sites
  // start at first_site); each chunk's sums shifted by those of the chunks before it.
  // Returns the sites done (fewer than at.size() when keep_going said stop).
  std::size_t run_chunks(const Eigen::VectorXd& theta, const std::vector<Chunk>& chunks, const State& first,
                  std::size_t first_site, std::vector<Vec3>& s_at, std::vector<PassJacobian>& j_at,
                  const std::vector<std::size_t>& at, std::vector<Vec3>* path_out,
                  const std::function<bool(std::size_t)>* keep_going) const;

  const InterpolationProblem& pb_;
  Integration integration_;
  Vec3 centre_;
  bool parallel_single_;  // R = I and single integration: the six-number Jacobian pass
  // theta-independent state at each chunk's start, from one pass over the counts (and
  // attitudes) on the first evaluation of a recording longer than one chunk
  mutable std::vector<State> chunk_starts_;
};

}  // namespace navbench::estimator
