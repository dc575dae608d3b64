// Default runtime options for sanitizer builds, linked into every evermap
// executable. Without them a corrupted length field in an MRPT rawlog makes
// MRPT's deserialiser request terabytes, which AddressSanitizer treats as a
// fatal error instead of letting std::bad_alloc reach the caller. The cap on
// one allocation (256 MiB) plays the role of the decoder's address-space
// limit, which cannot be used under ASan; zero-filling gigabytes for a
// hostile size field would otherwise take seconds per case.
#if defined(__SANITIZE_ADDRESS__)
#define EVERMAP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define EVERMAP_ASAN 1
#endif
#endif

#ifdef EVERMAP_ASAN
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:max_allocation_size_mb=256:"
         "detect_leaks=1:exitcode=86";
}
#endif
