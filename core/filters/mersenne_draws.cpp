#include "filters/mersenne_draws.h"

#if defined(__GLIBCXX__)
namespace bps {
namespace mersenne_detail {

std::uint_fast64_t (Rng::*words)[kWords] = nullptr;
std::size_t Rng::*index = nullptr;

namespace {

// Naming the private members is allowed in an explicit instantiation's arguments only; the
// instantiated static member's initialiser stores them where MersenneDraws finds them.
template <std::uint_fast64_t (Rng::*kWordsMember)[kWords], std::size_t Rng::*kIndexMember>
struct Expose {
  static inline const bool exposed = (words = kWordsMember, index = kIndexMember, true);
};
template struct Expose<&Rng::_M_x, &Rng::_M_p>;

}  // namespace
}  // namespace mersenne_detail
}  // namespace bps
#endif
