// The particle CSV reader (io/particle_csv.hpp) on what spreadsheet programs write: a UTF-8
// byte-order mark before the header is not part of the first column's name, and a header
// that names a column twice is refused with the line and both columns (not the last one
// silently winning).
#include "grainlab/io/particle_csv.hpp"

#include <gtest/gtest.h>

#include <string>

#include "grainlab/core/errors.hpp"
#include "support/scratch_dir.hpp"

namespace grainlab::io {
namespace {

class ParticleCsv : public testing::ScratchDirTest {};

TEST_F(ParticleCsv, AByteOrderMarkBeforeTheHeaderIsSkipped) {
    const auto path = write("bom.csv", "\xEF\xBB\xBFx,y,z,r,vx\n1e-3,2e-3,3e-3,5e-4,0.25\n");
    const auto records = read_particle_csv(path.string());
    ASSERT_EQ(records.size(), 1u);
    EXPECT_EQ(records[0].position.x, 1e-3);
    EXPECT_EQ(records[0].position.z, 3e-3);
    EXPECT_EQ(records[0].radius, 5e-4);
    EXPECT_EQ(records[0].velocity.x, 0.25);
}

TEST_F(ParticleCsv, ARepeatedColumnIsRefusedWithItsPlace) {
    const auto path = write("twice.csv", "x,y,z,r,r\n0,0,0,5e-4,6e-4\n");
    try {
        read_particle_csv(path.string());
        FAIL() << "accepted a repeated column";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("twice.csv:1: column 5 repeats 'r' (column 4)"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace grainlab::io
