#pragma once
// Raw bytes in and out, for copies that never leave the machine that wrote them (the aircraft
// model's copy with its judged surfaces, cli/model_cache.cpp): values as their bit patterns in
// this machine's byte order, strings and arrays after their length. The reader checks every
// length against what is left and remembers the first failure in `ok`, so a damaged copy reads
// as "no copy", never as wrong values (the copy's checksum is checked before, besides).
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

// Eigen's class templates, declared as Eigen itself declares them (Eigen/src/Core/util/
// ForwardDeclarations.h), so that this header needs no Eigen.
namespace Eigen {
template <typename Scalar, int Rows, int Cols, int Options, int MaxRows, int MaxCols>
class Matrix;
template <typename Scalar, int Dim>
class AlignedBox;
}  // namespace Eigen

namespace tres {

/// What may be copied as bytes: what the standard calls trivially copyable, fixed-size Eigen
/// vectors, matrices and boxes (their coefficients and nothing else, though their copy
/// constructors keep the standard from saying so), and structs of those that opt in by
/// specialising this (judge/src: a triangle, a tree node, a hull facet, the disc). A string, a
/// vector or a pointer is not: `raw` of one does not compile.
template <class T>
inline constexpr bool kByteCopyable = std::is_trivially_copyable_v<T>;
template <class S, int R, int C, int O, int MR, int MC>
inline constexpr bool kByteCopyable<Eigen::Matrix<S, R, C, O, MR, MC>> = R > 0 && C > 0 && kByteCopyable<S>;
template <class S, int D>
inline constexpr bool kByteCopyable<Eigen::AlignedBox<S, D>> = D > 0 && kByteCopyable<S>;

struct ByteWriter {
  std::string out;

  template <class T>
  void raw(const T& v) {
    static_assert(kByteCopyable<T>);
    out.append(reinterpret_cast<const char*>(static_cast<const void*>(&v)), sizeof(T));
  }
  void text(std::string_view s) {
    raw(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(kByteCopyable<T>);
    raw(static_cast<std::uint64_t>(v.size()));
    out.append(reinterpret_cast<const char*>(static_cast<const void*>(v.data())), v.size() * sizeof(T));
  }
};

struct ByteReader {
  std::string_view in;
  bool ok = true;

  template <class T>
  void raw(T& v) {
    static_assert(kByteCopyable<T>);
    if (!ok || in.size() < sizeof(T)) {
      ok = false;
      return;
    }
    std::memcpy(static_cast<void*>(&v), in.data(), sizeof(T));
    in.remove_prefix(sizeof(T));
  }
  /// A count of elements of `element_size` bytes that must still fit in what is left.
  std::uint64_t count(std::size_t element_size) {
    std::uint64_t n = 0;
    raw(n);
    if (!ok || n > in.size() / element_size) {
      ok = false;
      return 0;
    }
    return n;
  }
  void text(std::string& s) {
    const std::uint64_t n = count(1);
    s.assign(in.data(), n);
    in.remove_prefix(n);
  }
  template <class T>
  void array(std::vector<T>& v) {
    static_assert(kByteCopyable<T>);
    const std::uint64_t n = count(sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), in.data(), n * sizeof(T));
    in.remove_prefix(n * sizeof(T));
  }
};

}  // namespace tres
