// one small dense product of a controller tick, C = A B or A Bᵀ (or C + that), through a kernel
// libxsmm generates for its shape and this machine's instruction set (AVX2 or AVX-512; the
// environment's LIBXSMM_TARGET pins one): at the sizes of a tick (6-38) Eigen's general product
// spends more on packing and blocking than on the arithmetic. the kernel is made at the first
// call and again when the shape or a stride changes; where libxsmm makes none, Eigen's product.
#ifndef HBAL_QP_SMALL_PRODUCT_H_
#define HBAL_QP_SMALL_PRODUCT_H_

#include <Eigen/Core>

namespace hbal {

class SmallProduct {
 public:
  enum class Right { kAsIs, kTransposed };
  explicit SmallProduct(Right right = Right::kAsIs, bool accumulate = false)
      : transposed_(right == Right::kTransposed), accumulate_(accumulate) {}
  // c = a b (a bᵀ when kTransposed), or c += that when accumulate; column-major operands
  // (blocks of a matrix keep its stride), c not overlapping a or b; throws hbal::Error when the
  // sizes do not agree
  void Run(const Eigen::Ref<const Eigen::MatrixXd>& a, const Eigen::Ref<const Eigen::MatrixXd>& b,
           Eigen::Ref<Eigen::MatrixXd> c);
  // a kernel of libxsmm's does the shape of the last Run (false: Eigen's product did)
  bool generated() const { return kernel_ != nullptr; }
  // this build has libxsmm (debian's amd64 package; elsewhere every product is eigen's)
  static bool Available();

 private:
  using Kernel = void (*)(const double*, const double*, double*, ...);
  bool transposed_, accumulate_;
  // the shape and strides kernel_ was made for: m, n, k, lda, ldb, ldc
  Eigen::Index shape_[6] = {-1, -1, -1, -1, -1, -1};
  Kernel kernel_ = nullptr;
};

}  // namespace hbal

#endif  // HBAL_QP_SMALL_PRODUCT_H_
