#include "qp/small_product.h"

#include <algorithm>
#include <string>

// set by src/CMakeLists.txt where libxsmm is found
#ifndef HBAL_WITH_LIBXSMM
#define HBAL_WITH_LIBXSMM 0
#endif
#if HBAL_WITH_LIBXSMM
#include <libxsmm.h>
#endif

#include "model/util/error.h"

namespace hbal {

bool SmallProduct::Available() { return HBAL_WITH_LIBXSMM; }

void SmallProduct::Run(const Eigen::Ref<const Eigen::MatrixXd>& a,
                       const Eigen::Ref<const Eigen::MatrixXd>& b, Eigen::Ref<Eigen::MatrixXd> c) {
  const Eigen::Index m = c.rows(), n = c.cols(), k = a.cols();
  const Eigen::Index b_rows = transposed_ ? b.cols() : b.rows();
  const Eigen::Index b_cols = transposed_ ? b.rows() : b.cols();
  if (a.rows() != m || b_rows != k || b_cols != n) {
    throw Error("small product: " + std::to_string(a.rows()) + " x " + std::to_string(k) +
                " times " + std::to_string(b_rows) + " x " + std::to_string(b_cols) + " into " +
                std::to_string(m) + " x " + std::to_string(n));
  }
  const Eigen::Index shape[6] = {m, n, k, a.outerStride(), b.outerStride(), c.outerStride()};
  if (!std::equal(shape, shape + 6, shape_)) {
    std::copy(shape, shape + 6, shape_);
    kernel_ = nullptr;
#if HBAL_WITH_LIBXSMM
    // libxsmm's strides must cover its rows: a block of one column can report less
    if (m > 0 && n > 0 && k > 0 && shape[3] >= m && shape[4] >= (transposed_ ? n : k) &&
        shape[5] >= m) {
      const libxsmm_blasint mnk[3] = {static_cast<libxsmm_blasint>(m),
                                      static_cast<libxsmm_blasint>(n),
                                      static_cast<libxsmm_blasint>(k)};
      const libxsmm_blasint strides[3] = {static_cast<libxsmm_blasint>(shape[3]),
                                          static_cast<libxsmm_blasint>(shape[4]),
                                          static_cast<libxsmm_blasint>(shape[5])};
      const double alpha = 1, beta = accumulate_ ? 1 : 0;
      const int flags = transposed_ ? LIBXSMM_GEMM_FLAG_TRANS_B : LIBXSMM_GEMM_FLAG_NONE;
      const int prefetch = LIBXSMM_PREFETCH_NONE;
      kernel_ = reinterpret_cast<Kernel>(libxsmm_dmmdispatch(
          mnk[0], mnk[1], mnk[2], &strides[0], &strides[1], &strides[2], &alpha, &beta, &flags,
          &prefetch));
    }
#endif
  }
  if (kernel_) {
    kernel_(a.data(), b.data(), c.data());
    return;
  }
  if (transposed_) {
    if (accumulate_) {
      c.noalias() += a * b.transpose();
    } else {
      c.noalias() = a * b.transpose();
    }
  } else if (accumulate_) {
    c.noalias() += a * b;
  } else {
    c.noalias() = a * b;
  }
}

}  // namespace hbal
