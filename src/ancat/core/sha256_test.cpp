#include "ancat/core/sha256.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"

namespace ancat::core {
namespace {

// FIPS 180-4 test vectors (NIST's "SHA256ShortMsg" examples).
TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, OfAFileIsThatOfItsBytes) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("ancat_sha256_test_" + std::to_string(::getpid()) + ".bin");
  std::string bytes(200000, 'a');  // more than one read buffer
  bytes[123456] = '\0';
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(sha256_hex_of_file(path), sha256_hex(bytes));
  std::filesystem::remove(path);
  EXPECT_THROW(sha256_hex_of_file(path), IoError);
}

}  // namespace
}  // namespace ancat::core
