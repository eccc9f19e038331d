#pragma once
// The inner loops of the boundary integrals: sums of the Stokeslet and the stresslet of
// common/stokes_green.hpp (eq. 2.2 of [Pozrikidis2001]) over quadrature points and targets, stored
// as structures of arrays so that the loops vectorize: over the points for one target (long
// ranges), or over the targets for one point (a piece of a subdivision shared by many near
// targets). threed/boundary_integral.cpp decides which points each target sums.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace bendcap::threed {

/// The allocator of the per-state point arrays: resize() leaves the new doubles uninitialized
/// instead of zeroing them (the arrays are rebuilt for every new layout, and every entry is written
/// before it is read, so zeroing them would be a pass over memory for nothing).
template <class T>
struct UninitializedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitializedAllocator<U>;
  };
  UninitializedAllocator() = default;
  template <class U>
  UninitializedAllocator(const UninitializedAllocator<U>&) noexcept {}
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    if constexpr (sizeof...(Args) == 0)
      ::new (static_cast<void*>(p)) U;  // default-initialization: no value written
    else
      ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using PointArray = std::vector<double, UninitializedAllocator<double>>;

/// Quadrature points on the surface, structure of arrays: position, outward unit normal, weight
/// (rule weight times area element).
struct QuadraturePoints {
  PointArray x, y, z;
  PointArray nx, ny, nz;
  PointArray w;

  int size() const { return static_cast<int>(w.size()); }
  void resize(size_t n) {
    for (PointArray* v : {&x, &y, &z, &nx, &ny, &nz, &w}) v->resize(n);
  }
  void push_back(const Eigen::Vector3d& position, const Eigen::Vector3d& normal, double weight) {
    x.push_back(position(0)), y.push_back(position(1)), z.push_back(position(2));
    nx.push_back(normal(0)), ny.push_back(normal(1)), nz.push_back(normal(2));
    w.push_back(weight);
  }
};

/// A vector field at quadrature points, structure of arrays.
struct PointField {
  PointArray x, y, z;
  void resize(size_t n) { x.resize(n), y.resize(n), z.resize(n); }
};

/// The two kernels of eq. (2.2): the Stokeslet G acting on a density f, and the stresslet
/// K_ij = T_ijk n_k acting on (u - u0), u0 the field at the target (zero for the plain sum).
enum class KernelKind { stokeslet, stresslet };

/// w G(d) f = w (f / r + d (d.f) / r^3) or w K(d) v = -6 w d (d.v)(d.n) / r^5, d = x - x0; the
/// points never coincide with a target (singular elements use interior points only).
template <KernelKind kind>
inline void add_kernel(double dx, double dy, double dz, double w, double nx, double ny, double nz, double vx,
                       double vy, double vz, double& sx, double& sy, double& sz) {
  const double inv_r = 1.0 / std::sqrt(dx * dx + dy * dy + dz * dz);
  const double inv_r2 = inv_r * inv_r;
  const double d_dot_v = dx * vx + dy * vy + dz * vz;
  if constexpr (kind == KernelKind::stokeslet) {
    const double w_r = w * inv_r, c = d_dot_v * inv_r2;
    sx += w_r * (vx + dx * c);
    sy += w_r * (vy + dy * c);
    sz += w_r * (vz + dz * c);
  } else {
    const double c = -6.0 * w * (dx * nx + dy * ny + dz * nz) * d_dot_v * (inv_r2 * inv_r2 * inv_r);
    sx += c * dx;
    sy += c * dy;
    sz += c * dz;
  }
}

/// sum over points q in [begin, end) of the kernel for one target at x0 (field value u0 there):
/// vectorized over the points.
template <KernelKind kind>
inline Eigen::Vector3d sum_over_points(const QuadraturePoints& p, const PointField& f, int begin, int end,
                                       const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
  const double *X = p.x.data(), *Y = p.y.data(), *Z = p.z.data(), *W = p.w.data();
  const double *NX = p.nx.data(), *NY = p.ny.data(), *NZ = p.nz.data();
  const double *FX = f.x.data(), *FY = f.y.data(), *FZ = f.z.data();
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2), u0x = u0(0), u0y = u0(1), u0z = u0(2);
  double sx = 0.0, sy = 0.0, sz = 0.0;
#pragma omp simd reduction(+ : sx, sy, sz)
  for (int q = begin; q < end; ++q)
    add_kernel<kind>(X[q] - x0x, Y[q] - x0y, Z[q] - x0z, W[q], NX[q], NY[q], NZ[q], FX[q] - u0x, FY[q] - u0y,
                     FZ[q] - u0z, sx, sy, sz);
  return {sx, sy, sz};
}

/// The same sum over `count` blocks of Width consecutive points, block b starting at point first[b]:
/// one Width-wide vector step a block, the partial sums kept per lane until the end (a list of
/// Width-point pieces, too short each to vectorize alone).
template <KernelKind kind, int Width>
inline Eigen::Vector3d sum_over_blocks(const QuadraturePoints& p, const PointField& f, const int* first, int count,
                                       const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
  const double *X = p.x.data(), *Y = p.y.data(), *Z = p.z.data(), *W = p.w.data();
  const double *NX = p.nx.data(), *NY = p.ny.data(), *NZ = p.nz.data();
  const double *FX = f.x.data(), *FY = f.y.data(), *FZ = f.z.data();
  const double x0x = x0(0), x0y = x0(1), x0z = x0(2), u0x = u0(0), u0y = u0(1), u0z = u0(2);
  double sx[Width] = {}, sy[Width] = {}, sz[Width] = {};
  for (int b = 0; b < count; ++b) {
    const int o = first[b];
#pragma omp simd
    for (int q = 0; q < Width; ++q)
      add_kernel<kind>(X[o + q] - x0x, Y[o + q] - x0y, Z[o + q] - x0z, W[o + q], NX[o + q], NY[o + q], NZ[o + q],
                       FX[o + q] - u0x, FY[o + q] - u0y, FZ[o + q] - u0z, sx[q], sy[q], sz[q]);
  }
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  for (int q = 0; q < Width; ++q) s += Eigen::Vector3d(sx[q], sy[q], sz[q]);
  return s;
}

/// Targets (position, field value) with their sums, structure of arrays, in lanes of
/// kTargetLanes (the arrays padded to whole lanes).
constexpr int kTargetLanes = 8;
struct TargetBlock {
  std::vector<double> x, y, z, ux, uy, uz, sx, sy, sz;
  int count = 0;
  int size() const { return count; }
  /// m targets, sums zero.
  void resize(int m) {
    count = m;
    const int padded = (m + kTargetLanes - 1) / kTargetLanes * kTargetLanes;
    for (std::vector<double>* v : {&x, &y, &z, &ux, &uy, &uz}) v->resize(padded);
    for (std::vector<double>* v : {&sx, &sy, &sz}) v->assign(padded, 0.0);
  }
  void set(int k, const Eigen::Vector3d& x0, const Eigen::Vector3d& u0) {
    x[k] = x0(0), y[k] = x0(1), z[k] = x0(2), ux[k] = u0(0), uy[k] = u0(1), uz[k] = u0(2);
  }
  Eigen::Vector3d sum(int k) const { return {sx[k], sy[k], sz[k]}; }
};

/// Adds the kernel of the points [begin, end) to the sums of every target of the block (all set):
/// kTargetLanes targets at a time, their sums kept in registers over the points (vectorized over
/// the targets; for groups with more targets than points). The padding lanes repeat target 0.
template <KernelKind kind>
inline void sum_to_targets(const QuadraturePoints& p, const PointField& f, int begin, int end, TargetBlock& b) {
  constexpr int L = kTargetLanes;
  for (int k = b.size(); k < static_cast<int>(b.x.size()); ++k)
    b.set(k, Eigen::Vector3d(b.x[0], b.y[0], b.z[0]), Eigen::Vector3d(b.ux[0], b.uy[0], b.uz[0]));
  const double *X = p.x.data(), *Y = p.y.data(), *Z = p.z.data(), *W = p.w.data();
  const double *NX = p.nx.data(), *NY = p.ny.data(), *NZ = p.nz.data();
  const double *FX = f.x.data(), *FY = f.y.data(), *FZ = f.z.data();
  for (int k0 = 0; k0 < static_cast<int>(b.x.size()); k0 += L) {
    double tx[L], ty[L], tz[L], ux[L], uy[L], uz[L], sx[L] = {}, sy[L] = {}, sz[L] = {};
    for (int l = 0; l < L; ++l)
      tx[l] = b.x[k0 + l], ty[l] = b.y[k0 + l], tz[l] = b.z[k0 + l], ux[l] = b.ux[k0 + l], uy[l] = b.uy[k0 + l],
      uz[l] = b.uz[k0 + l];
    for (int q = begin; q < end; ++q) {
      const double x = X[q], y = Y[q], z = Z[q], w = W[q], nx = NX[q], ny = NY[q], nz = NZ[q];
      const double fx = FX[q], fy = FY[q], fz = FZ[q];
#pragma omp simd
      for (int l = 0; l < L; ++l)
        add_kernel<kind>(x - tx[l], y - ty[l], z - tz[l], w, nx, ny, nz, fx - ux[l], fy - uy[l], fz - uz[l], sx[l],
                         sy[l], sz[l]);
    }
    for (int l = 0; l < L; ++l) b.sx[k0 + l] += sx[l], b.sy[k0 + l] += sy[l], b.sz[k0 + l] += sz[l];
  }
}

}  // namespace bendcap::threed
