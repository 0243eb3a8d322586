// Absurd sizes in a hand-crafted file are rejected before anything is allocated for
// them: this test binary replaces the global operator new to record the largest single
// request while a file is decoded.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <functional>
#include <new>

#include "io/error.hpp"
#include "io/map_file.hpp"
#include "mapio/map_test_util.hpp"

namespace {
std::atomic<std::size_t> g_largest_request{0};

void* allocate(std::size_t n) {
  std::size_t seen = g_largest_request.load(std::memory_order_relaxed);
  while (n > seen && !g_largest_request.compare_exchange_weak(seen, n, std::memory_order_relaxed)) {
  }
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return allocate(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace umbra {
namespace {

using namespace mapio::test;

constexpr std::size_t kAllowedBytes = 1u << 20;  // the files here are about 1 KB

struct Outcome {
  std::string message;  ///< of the MapFormatError; empty if none
  std::size_t largest_allocation = 0;
};

Outcome decode(const Bytes& b) {
  Outcome out;
  g_largest_request = 0;
  try {
    io::decode_map(b, "crafted.umap");
  } catch (const MapFormatError& e) {
    out.largest_allocation = g_largest_request;
    out.message = e.what();
    return out;
  } catch (const std::bad_alloc&) {
    out.largest_allocation = g_largest_request;
    out.message = "bad_alloc";
    return out;
  }
  out.largest_allocation = g_largest_request;
  return out;
}

TEST(MapAllocation, TheTrackerSeesAllocations) {
  g_largest_request = 0;
  std::vector<char> v(3u << 20);
  EXPECT_GE(g_largest_request.load(), v.size());
}

TEST(MapAllocation, AbsurdSizesAreRejectedWithoutAllocating) {
  const Bytes good = io::encode_map(make_map(3, 4));
  const Layout l = layout(good);
  const std::size_t head = l.head();
  const std::uint64_t tera = std::uint64_t{1} << 40;
  struct Case {
    const char* name;
    const char* expect;
    bool reseal;
    std::function<void(Bytes&)> patch;
  };
  const std::vector<Case> cases = {
      {"2^40 points", "too few for HEAD's 3 frames and 1099511627776 points", true,
       [&](Bytes& b) { set_u64(b, head + 64, tera); }},
      {"2^40 frames", "too few for HEAD's 1099511627776 frames", true,
       [&](Bytes& b) { set_u64(b, head + 56, tera); }},
      {"2^64-1 points", "18446744073709551615 points", true, [&](Bytes& b) { set_u64(b, head + 64, ~std::uint64_t{0}); }},
      {"frame with 2^32-1 points", "claims 4294967295 points", true,
       [&](Bytes& b) { set_u32(b, l.frames[1].body + 4, 0xFFFFFFFFu); }},
      {"frame record of 4 GiB", "runs past the end of the FRMS section", false,
       [&](Bytes& b) { set_u32(b, l.frames[1].start, 0xFFFFFFF0u); }},
      {"frame record of 4 GiB in a huge section", "truncated", false, [&](Bytes& b) {
         set_u64(b, l.section("FRMS").start + 8, std::uint64_t{1} << 62);
         set_u32(b, l.frames[1].start, 0xFFFFFFF0u);
       }},
      {"HEAD of 2^62 bytes", "HEAD: truncated (or a corrupted length)", false,
       [&](Bytes& b) { set_u64(b, l.sections[0].start + 8, std::uint64_t{1} << 62); }},
      {"PROV of 2^64-1 bytes", "PROV: truncated (or a corrupted length)", false,
       [&](Bytes& b) { set_u64(b, l.section("PROV").start + 8, ~std::uint64_t{0}); }},
      {"2^32-1 provenance entries", "PROV.count", true,
       [&](Bytes& b) { set_u32(b, l.section("PROV").payload, 0xFFFFFFFFu); }},
      {"4 GiB provenance key", "PROV.entry 0 key: runs past", true,
       [&](Bytes& b) { set_u32(b, l.section("PROV").payload + 4, 0xFFFFFFFFu); }},
      {"END of 2^63 bytes", "END: truncated", false,
       [&](Bytes& b) { set_u64(b, l.section("END ").start + 8, std::uint64_t{1} << 63); }},
  };
  for (const Case& c : cases) {
    Bytes b = good;
    c.patch(b);
    if (c.reseal) reseal(b);
    const Outcome o = decode(b);
    EXPECT_NE(o.message.find(c.expect), std::string::npos) << c.name << ": " << o.message;
    EXPECT_LT(o.largest_allocation, kAllowedBytes) << c.name;
  }
}

TEST(MapAllocation, HandCraftedHeaderFromScratch) {
  // Magic, then a HEAD claiming 2^40 points and nothing else: built byte by byte.
  const std::string magic = "UMBRA-MAP 1\n";
  Bytes b(magic.begin(), magic.end());
  const std::size_t start = b.size();
  b.resize(start + 16 + 72 + 4, 0);
  set_u32(b, start, tag("HEAD"));
  set_u32(b, start + 4, 1);
  set_u64(b, start + 8, 72);
  set_u64(b, start + 16 + 56, 1);                      // one frame
  set_u64(b, start + 16 + 64, std::uint64_t{1} << 40);  // 2^40 points (16 TiB)
  set_u32(b, start + 16 + 72, crc(b, start, start + 16 + 72));
  const Outcome o = decode(b);
  EXPECT_NE(o.message.find("before the END section (HEAD's 1 frames and 1099511627776 points cannot fit in the 0 bytes"), std::string::npos) << o.message;
  EXPECT_LT(o.largest_allocation, kAllowedBytes);

  const std::string dir = test_dir();
  write_file(dir + "crafted.umap", b);
  g_largest_request = 0;
  EXPECT_THROW(io::read_map(dir + "crafted.umap"), MapFormatError);
  EXPECT_THROW(io::read_map_info(dir + "crafted.umap"), MapFormatError);
  EXPECT_LT(g_largest_request.load(), kAllowedBytes);
}

}  // namespace
}  // namespace umbra
