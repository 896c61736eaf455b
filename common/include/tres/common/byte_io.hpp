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

namespace tres {

/// What may be copied as bytes: numbers and plain structs of them, fixed-size Eigen vectors,
/// matrices and boxes (which the standard does not call trivially copyable, having copy
/// constructors of their own, but which are their coefficients and nothing else).
template <class T>
inline constexpr bool kPlain = std::is_standard_layout_v<T> && !std::is_pointer_v<T>;

struct ByteWriter {
  std::string out;

  template <class T>
  void raw(const T& v) {
    static_assert(kPlain<T>);
    out.append(reinterpret_cast<const char*>(static_cast<const void*>(&v)), sizeof(T));
  }
  void text(std::string_view s) {
    raw(static_cast<std::uint64_t>(s.size()));
    out += s;
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(kPlain<T>);
    raw(static_cast<std::uint64_t>(v.size()));
    out.append(reinterpret_cast<const char*>(static_cast<const void*>(v.data())), v.size() * sizeof(T));
  }
};

struct ByteReader {
  std::string_view in;
  bool ok = true;

  template <class T>
  void raw(T& v) {
    static_assert(kPlain<T>);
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
    static_assert(kPlain<T>);
    const std::uint64_t n = count(sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), in.data(), n * sizeof(T));
    in.remove_prefix(n * sizeof(T));
  }
};

}  // namespace tres
