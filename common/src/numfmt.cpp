#include "tres/common/numfmt.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "tres/common/error.hpp"

namespace tres {
namespace {

// "00".."99", for writing two digits at a time.
constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

/// Writes the two digits of v < 100 at p.
void write_pair(char* p, std::uint32_t v) { std::memcpy(p, kDigitPairs + static_cast<std::size_t>(v) * 2, 2); }

/// Writes the decimal digits of `v` (> 0) ending just before `end`; returns where they start.
/// Eight digits at a time while more than eight are left, in 32-bit arithmetic (a double's
/// shortest digits are up to 17: two 64-bit steps instead of eight).
char* write_digits_backwards(char* end, std::uint64_t v) {
  while (v >= 100000000) {
    const auto chunk = static_cast<std::uint32_t>(v % 100000000);
    v /= 100000000;
    const std::uint32_t hi = chunk / 10000;
    const std::uint32_t lo = chunk % 10000;
    end -= 8;
    write_pair(end, hi / 100);
    write_pair(end + 2, hi % 100);
    write_pair(end + 4, lo / 100);
    write_pair(end + 6, lo % 100);
  }
  auto w = static_cast<std::uint32_t>(v);
  while (w >= 100) {
    end -= 2;
    write_pair(end, w % 100);
    w /= 100;
  }
  if (w >= 10) {
    end -= 2;
    write_pair(end, w);
  } else {
    *--end = static_cast<char>('0' + w);
  }
  return end;
}

constexpr std::uint64_t kPow10[] = {1ULL,
                                    10ULL,
                                    100ULL,
                                    1000ULL,
                                    10000ULL,
                                    100000ULL,
                                    1000000ULL,
                                    10000000ULL,
                                    100000000ULL,
                                    1000000000ULL,
                                    10000000000ULL,
                                    100000000000ULL,
                                    1000000000000ULL,
                                    10000000000000ULL,
                                    100000000000000ULL,
                                    1000000000000000ULL,
                                    10000000000000000ULL,
                                    100000000000000000ULL,
                                    1000000000000000000ULL,
                                    10000000000000000000ULL};

/// Decimal digits of v (> 0): log10 from the bit width (1233 / 4096 ~ log10 2), then one compare.
int digit_count(std::uint64_t v) {
  const int t = (static_cast<int>(std::bit_width(v)) * 1233) >> 12;
  return t + (v >= kPow10[t] ? 1 : 0);
}

// The shortest digits of |x| come from Dragonbox (fmt's to_decimal, which fmt itself formats
// with), about a fifth of the work of std::to_chars's Ryu with its general-purpose wrapper;
// both give the shortest digit string that reads back to x and, among those, the nearest to x.
// The layout follows std::to_chars(double) without a format, which is printf's %f or %e,
// whichever is shorter, %f on a tie. The one case laid out differently there, a whole number
// too large to be exact in a double, is left to std::to_chars. tests/common/test_numfmt.cpp
// compares both on every kind of double.
//
// Returns nullptr (nothing written) when std::to_chars must do it, else the end of the text.
char* write_fast(char* p, double x) {
  const auto dec = fmt::detail::dragonbox::to_decimal(std::fabs(x));
  const std::uint64_t digits = dec.significand;
  const int n = digit_count(digits);
  const int e = dec.exponent;  // |x| = digits * 10^e
  const int sci_exp = e + n - 1;
  const int sci_exp_abs = sci_exp < 0 ? -sci_exp : sci_exp;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (sci_exp_abs >= 100 ? 3 : 2);
  const int fixed_len = e >= 0 ? n + e : (n + e > 0 ? n + 1 : 2 - e);

  if (x < 0) *p++ = '-';
  if (fixed_len <= sci_len) {
    if (e >= 0) {
      if (n + e > 15) return nullptr;  // beyond 10^15: to_chars writes the double's exact integer
      char* const end = p + n;
      write_digits_backwards(end, digits);
      std::memset(end, '0', static_cast<std::size_t>(e));
      p = end + e;
    } else if (n + e > 0) {
      // ddd.ddd: the digits one place to the right, then the whole part (mostly one to three
      // digits) moved back over the gap and the point put in it; no copy of a run-time length,
      // which is a library call.
      write_digits_backwards(p + n + 1, digits);
      const int whole = n + e;
      for (int i = 0; i < whole; ++i) p[i] = p[i + 1];
      p[whole] = '.';
      p += n + 1;
    } else {
      // 0.000ddd
      *p++ = '0';
      *p++ = '.';
      std::memset(p, '0', static_cast<std::size_t>(-e - n));
      p += -e - n;
      p += n;
      write_digits_backwards(p, digits);
    }
  } else {
    // d.ddde+XX: the digits one place to the right, the first moved back and the point after it.
    write_digits_backwards(p + n + 1, digits);
    p[0] = p[1];
    if (n > 1) {
      p[1] = '.';
      p += n + 1;
    } else {
      p += 1;
    }
    *p++ = 'e';
    *p++ = sci_exp < 0 ? '-' : '+';
    if (sci_exp_abs >= 100) {
      *p++ = static_cast<char>('0' + sci_exp_abs / 100);
      std::memcpy(p, kDigitPairs + static_cast<std::size_t>(sci_exp_abs % 100) * 2, 2);
    } else {
      std::memcpy(p, kDigitPairs + static_cast<std::size_t>(sci_exp_abs) * 2, 2);
    }
    p += 2;
  }
  return p;
}

}  // namespace

char* write_shortest(char* out, double x) {
  if (!std::isfinite(x)) throw InternalError("non-finite number in an output file");
  if (x == 0.0) {  // fold -0 so that sign noise never changes the bytes
    *out = '0';
    return out + 1;
  }
  if (char* const end = write_fast(out, x)) return end;
  return std::to_chars(out, out + kShortestMaxChars, x).ptr;
}

void append_shortest(std::string& out, double x) {
  char buf[kShortestMaxChars];
  out.append(buf, write_shortest(buf, x));
}

std::string shortest(double x) {
  std::string s;
  append_shortest(s, x);
  return s;
}

std::string shortest_reference(double x) {
  if (!std::isfinite(x)) throw InternalError("non-finite number in an output file");
  if (x == 0.0) x = 0.0;
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

}  // namespace tres
