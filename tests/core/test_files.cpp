#include <gtest/gtest.h>

#include "seaload/core/files.hpp"
#include "seaload/core/parse.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Files, Sha256MatchesFips180Examples) {
  // FIPS 180-2, appendix B.1 and the empty message.
  EXPECT_EQ(sha256_of_bytes("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_of_bytes(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Files, AtomicWriteLeavesNothingWhenWritingFails) {
  test::TempDir dir;
  EXPECT_THROW(write_file_atomically(dir / "out.txt",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw Error("interrupted");
                                     }),
               Error);
  EXPECT_EQ(dir.entries(), 0);
  write_file_atomically(dir / "out.txt", [](std::ostream& out) { out << "whole"; });
  EXPECT_EQ(read_file(dir / "out.txt"), "whole");
  EXPECT_EQ(dir.entries(), 1);
}

TEST(Parse, Vec3AndErrors) {
  EXPECT_EQ(parse_vec3("1,-2.5,3e1", "--cog"), Vec3(1, -2.5, 30));
  test::expect_input_error([] { parse_vec3("1,2", "--cog"); }, {"--cog", "three numbers", "'1,2'"});
  test::expect_input_error([] { parse_vec3("1,x,2", "--ref"); }, {"--ref", "'x'"});
  test::expect_input_error([] { parse_real("nan", "--mass"); }, {"--mass", "finite"});
}
