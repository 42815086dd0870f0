#include "estimator/interpolation_pass.h"

#include <algorithm>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace navbench::estimator {

InterpolationPass::InterpolationPass(const InterpolationProblem& pb, Integration integration, const Vec3& centre)
    : pb_(pb), integration_(integration), centre_(centre),
      parallel_single_(pb.q_nb.empty() && integration == Integration::kSingle) {}

Mat3 InterpolationPass::R_nb(std::size_t j) const {
  return pb_.q_nb.empty() ? Mat3(Mat3::Identity()) : pb_.q_nb[j - 1].toRotationMatrix();
}

std::vector<InterpolationPass::Chunk> InterpolationPass::chunks_for(const std::vector<std::size_t>& at) const {
  const std::size_t n = pb_.counts.size();
  std::vector<Chunk> chunks;
  for (std::size_t first = 1; first <= n; first += kChunkSamples) {
    Chunk c;
    c.first = first;
    c.last = std::min(n, first + kChunkSamples - 1);
    c.site_begin = static_cast<std::size_t>(std::lower_bound(at.begin(), at.end(), c.first) - at.begin());
    c.site_end = static_cast<std::size_t>(std::lower_bound(at.begin(), at.end(), c.last + 1) - at.begin());
    chunks.push_back(c);
  }
  return chunks;
}

namespace {

// d acc / d (p, q) for a sample read as a~ (centred counts) at attitude R: [R diag(a~), -R]
void acceleration_jacobian(const Mat3& R, const Vec3& a, Eigen::Matrix<double, 3, 6>& dacc_pq) {
  for (int c = 0; c < 3; ++c) dacc_pq.col(c) = R.col(c) * a[c];
  dacc_pq.rightCols<3>() = -R;
}

// Kahan's compensated sum: a chunk's sums reach 1e5 counts s and are multiplied by the scale
// and cancelled against the offset's t q; summed plainly, they lose 1e-6 of a count s, and
// the chunk's start velocity 1e-7 m/s.
template <class M>
struct CompensatedSum {
  M sum = M::Zero(), lost = M::Zero();
  void add(const M& x) {
    const M y = x - lost;
    const M t = sum + y;
    lost = (t - sum) - y;
    sum = t;
  }
};

}  // namespace

// Each chunk's sums of d v / d (p, q) from zero, in parallel, then added up in chunk order.
void InterpolationPass::compute_chunk_starts() const {
  const std::vector<Chunk> chunks = chunks_for({});
  if (chunk_starts_.size() == chunks.size()) return;
  using Mat36 = Eigen::Matrix<double, 3, 6>;
  std::vector<CompensatedSum<Mat36>> dv_pq(chunks.size());
  std::vector<CompensatedSum<Vec3>> sum_a(chunks.size());
  const double dt = pb_.dt_s;
  tbb::parallel_for(std::size_t{0}, chunks.size(), [&](std::size_t c) {
    for (std::size_t j = chunks[c].first; j <= chunks[c].last; ++j) {
      const Vec3 a = pb_.counts[j - 1] - centre_;
      if (parallel_single_) {
        sum_a[c].add(dt * a);
        continue;
      }
      Mat36 dacc_pq;
      acceleration_jacobian(R_nb(j), a, dacc_pq);
      dv_pq[c].add(dt * dacc_pq);
    }
  });
  chunk_starts_.assign(chunks.size(), State{});
  CompensatedSum<Mat36> dv_pq_before;
  CompensatedSum<Vec3> sum_a_before;
  for (std::size_t c = 1; c < chunks.size(); ++c) {
    dv_pq_before.add(dv_pq[c - 1].sum);
    sum_a_before.add(sum_a[c - 1].sum);
    State& start = chunk_starts_[c];
    start.dv_pq = dv_pq_before.sum;
    start.sum_a = sum_a_before.sum;
    start.t_s = static_cast<double>(chunks[c].first - 1) * dt;
  }
}

bool InterpolationPass::run(const Eigen::VectorXd& theta, const Chunk& chunk, State& st, std::vector<Vec3>& s_at,
                            std::vector<PassJacobian>& j_at, const std::vector<std::size_t>& at, std::vector<Vec3>* path,
                            std::size_t& site, const std::function<bool(std::size_t)>* keep_going) const {
  const Vec3 p = theta.segment<3>(0), q = theta.segment<3>(3);
  const Vec3 g = pb_.free_board ? Vec3(theta.segment<3>(6)) : Vec3(Vec3::Zero());
  const double dt = pb_.dt_s;
  auto record = [&](std::size_t k) {
    const std::size_t before = site;
    for (; site < chunk.site_end && at[site] == k; ++site) {
      s_at[site] = st.s_n;
      j_at[site] = st.ds;
    }
    if (path) (*path)[k] = st.s_n;
    return !keep_going || site == before || (*keep_going)(site);
  };
  if (parallel_single_) {
    // a parallel board (R = I): dv / dtheta = [dt sum a~ (diagonal), -t I], six numbers
    // instead of a 3 x 9 product per sample (most of the pass's cost)
    const Vec3& d = pb_.travel_axis_b;
    for (std::size_t j = chunk.first; j <= chunk.last; ++j) {
      const Vec3 a = pb_.counts[j - 1] - centre_;
      st.v_n += dt * (p.cwiseProduct(a) - q);
      st.sum_a += dt * a;
      st.t_s += dt;
      const double speed = st.v_n.norm();
      st.s_n += dt * speed * d;
      if (speed > 0) {
        // v^T dv = [v . sum_a (per axis), -t v]; the products grouped as the general pass
        // groups them, so that both give the same numbers to the last bit
        const Vec3 k = (dt / speed) * d;
        st.ds.leftCols<3>() += k * st.v_n.cwiseProduct(st.sum_a).transpose();
        st.ds.middleCols<3>(3) += k * (st.v_n * -st.t_s).transpose();
      }
      if (!record(j)) return false;
    }
    return true;
  }
  // dv / dtheta's gravity columns are -t I: kept as t, not summed as nine numbers per
  // sample (the same values to the last bit; 18 of the pass's per-sample products and sums saved)
  Eigen::Matrix<double, 3, 6> dacc_pq;
  const bool with_gravity = pb_.free_board;
  for (std::size_t j = chunk.first; j <= chunk.last; ++j) {
    const Mat3 R = R_nb(j);
    const Vec3 a = pb_.counts[j - 1] - centre_;
    acceleration_jacobian(R, a, dacc_pq);
    st.v_n += dt * (R * (p.cwiseProduct(a) - q) - g);
    st.dv_pq += dt * dacc_pq;
    st.t_s += dt;
    if (integration_ == Integration::kDouble) {
      st.s_n += dt * st.v_n;
      st.ds.leftCols<6>() += dt * st.dv_pq;
      if (with_gravity) st.ds.rightCols<3>().diagonal().array() += dt * -st.t_s;
    } else {
      const Vec3 direction = R * pb_.travel_axis_b;
      const double speed = st.v_n.norm();
      st.s_n += dt * speed * direction;
      if (speed > 0) {
        const Vec3 k = (dt / speed) * direction;
        st.ds.leftCols<6>() += k * (st.v_n.transpose() * st.dv_pq);
        if (with_gravity) st.ds.rightCols<3>() += k * (st.v_n * -st.t_s).transpose();
      }
    }
    if (!record(j)) return false;
  }
  return true;
}

void InterpolationPass::evaluate(const Eigen::VectorXd& theta, const std::vector<std::size_t>& at, std::vector<Vec3>& s_at,
                                 std::vector<PassJacobian>& j_at, std::vector<Vec3>* path_out,
                                 const std::function<bool(std::size_t)>* keep_going) const {
  s_at.resize(at.size());
  j_at.resize(at.size());
  if (path_out) path_out->resize(pb_.counts.size() + 1);
  auto done = [&](std::size_t sites) {
    s_at.resize(sites);
    j_at.resize(sites);
  };
  State st;
  st.v_n = pb_.v0_n;
  st.s_n = pb_.start_n;
  std::size_t site = 0;
  for (; site < at.size() && at[site] == 0; ++site) {
    s_at[site] = st.s_n;
    j_at[site] = st.ds;
  }
  if (path_out) (*path_out)[0] = st.s_n;
  if (site > 0 && keep_going && !(*keep_going)(site)) return done(site);
  const std::vector<Chunk> chunks = chunks_for(at);
  if (chunks.size() == 1) {
    // one chunk: one loop, and a trial Levenberg-Marquardt will reject stops at the first fix that shows it
    run(theta, chunks[0], st, s_at, j_at, at, path_out, site, keep_going);
    return done(site);
  }
  compute_chunk_starts();
  done(run_chunks(theta, chunks, st, site, s_at, j_at, at, path_out, keep_going));
}

InterpolationPass::State InterpolationPass::start_of(std::size_t c, const Eigen::VectorXd& theta) const {
  // the velocity at the chunk's start from its theta-independent sums; position and
  // Jacobian from zero, shifted by the earlier chunks' sums afterwards
  State start = chunk_starts_[c];
  const Vec3 p = theta.segment<3>(0), q = theta.segment<3>(3);
  const Vec3 g = pb_.free_board ? Vec3(theta.segment<3>(6)) : Vec3(Vec3::Zero());
  const Eigen::Matrix<double, 6, 1> pq = theta.head<6>();
  start.v_n = parallel_single_ ? Vec3(pb_.v0_n + p.cwiseProduct(start.sum_a) - q * start.t_s)
                               : Vec3(pb_.v0_n + start.dv_pq * pq - start.t_s * g);
  return start;
}

std::size_t InterpolationPass::run_chunks(const Eigen::VectorXd& theta, const std::vector<Chunk>& chunks, const State& first,
                                          std::size_t first_site, std::vector<Vec3>& s_at, std::vector<PassJacobian>& j_at,
                                          const std::vector<std::size_t>& at, std::vector<Vec3>* path_out,
                                          const std::function<bool(std::size_t)>* keep_going) const {
  std::vector<State> ends(chunks.size());
  Vec3 offset_s = Vec3::Zero();
  PassJacobian offset_ds = PassJacobian::Zero();
  std::vector<Vec3> chunk_offset_s(chunks.size(), Vec3::Zero());
  std::vector<PassJacobian> chunk_offset_ds(chunks.size(), PassJacobian::Zero());
  // chunks go in waves, so that a trial whose early fixes already decide its rejection
  // stops after a wave; when the pass stops changes nothing in the numbers it returns
  const auto wave = static_cast<std::size_t>(2 * std::max(1, tbb::this_task_arena::max_concurrency()));
  for (std::size_t w0 = 0; w0 < chunks.size(); w0 += wave) {
    const std::size_t w1 = std::min(chunks.size(), w0 + wave);
    tbb::parallel_for(w0, w1, [&](std::size_t c) {
      State local = c == 0 ? first : start_of(c, theta);
      std::size_t site = c == 0 ? first_site : chunks[c].site_begin;
      run(theta, chunks[c], local, s_at, j_at, at, path_out, site, nullptr);
      ends[c] = local;
    });
    for (std::size_t c = w0; c < w1; ++c) {
      chunk_offset_s[c] = offset_s;
      chunk_offset_ds[c] = offset_ds;
      offset_s += ends[c].s_n;
      offset_ds += ends[c].ds;
    }
    tbb::parallel_for(std::max<std::size_t>(w0, 1), w1, [&](std::size_t c) {
      for (std::size_t i = chunks[c].site_begin; i < chunks[c].site_end; ++i) {
        s_at[i] += chunk_offset_s[c];
        j_at[i] += chunk_offset_ds[c];
      }
      if (path_out)
        for (std::size_t k = chunks[c].first; k <= chunks[c].last; ++k) (*path_out)[k] += chunk_offset_s[c];
    });
    if (keep_going && !(*keep_going)(chunks[w1 - 1].site_end)) return chunks[w1 - 1].site_end;
  }
  return chunks.back().site_end;
}

}  // namespace navbench::estimator
