// Whether this build runs under AddressSanitizer (GCC and Clang say so in different ways). The
// memory caches of the engine are off there, so that a use after free is still caught.
#pragma once

namespace hcut::geodesic_detail {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace hcut::geodesic_detail
