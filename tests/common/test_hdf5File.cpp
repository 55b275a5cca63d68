// The shared HDF5 layer (common/hdf5File): what it writes it reads back unchanged, in
// the types docs/file-formats.md names, and its errors name the file the user knows.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <hdf5.h>

#include "common/hdf5File.hpp"

namespace fs = std::filesystem;
using wetgran::common::Hdf5File;

namespace {
fs::path scratch(const std::string& name) {
  return fs::temp_directory_path() / ("wetgran-hdf5-" + std::to_string(::getpid()) + "-" + name);
}
}  // namespace

TEST(Hdf5File, RoundTripOfEveryKind) {
  const std::string path = scratch("all.h5").string();
  {
    Hdf5File f(path, Hdf5File::Mode::create);
    f.createGroup("/g");
    f.write("/g/d", std::vector<double>{1.5, -2.25});
    f.write("/g/u64", std::vector<std::uint64_t>{1, 1ull << 60});
    f.write("/g/u32", std::vector<std::uint32_t>{7, 8, 9});
    f.write("/g/u8", std::vector<std::uint8_t>{0, 2});
    f.write("/g/v", std::vector<Eigen::Vector3d>{{1, 2, 3}, {4, 5, 6}});
    f.writeRows("/g/m", std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}, 9);
    f.writeRows("/g/q", std::vector<std::int32_t>{0, 1, 2, 3}, 4);
    f.writeText("/g/t", "text");
    f.setAttribute("/g", "x", 0.125);
    f.setAttribute("/g", "n", std::int64_t{-3});
    f.setAttribute("/g", "s", std::string("variable"));
    f.setFixedTextAttribute("/g", "fixed", "exactly full");
    f.setFixedTextAttribute("/g", "empty", "");
    f.close();
  }
  EXPECT_TRUE(wetgran::common::isHdf5File(path));
  const Hdf5File f(path, Hdf5File::Mode::read);
  EXPECT_EQ(f.readDoubles("/g/d"), (std::vector<double>{1.5, -2.25}));
  EXPECT_EQ(f.readUint64("/g/u64"), (std::vector<std::uint64_t>{1, 1ull << 60}));
  EXPECT_EQ(f.readUint32("/g/u32"), (std::vector<std::uint32_t>{7, 8, 9}));
  EXPECT_EQ(f.readDoubles("/g/u32"), (std::vector<double>{7, 8, 9}));  // converted on read
  EXPECT_EQ(f.readUint8("/g/u8"), (std::vector<std::uint8_t>{0, 2}));
  EXPECT_EQ(f.readVec3("/g/v").at(1), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(f.readDoubles("/g/m", 9).size(), 9u);
  EXPECT_EQ(f.readText("/g/t"), "text");
  EXPECT_EQ(f.doubleAttribute("/g", "x"), 0.125);
  EXPECT_EQ(f.integerAttribute("/g", "n"), -3);
  EXPECT_EQ(f.textAttribute("/g", "s"), "variable");
  EXPECT_EQ(f.textAttribute("/g", "fixed"), "exactly full");
  EXPECT_EQ(f.textAttribute("/g", "empty"), "");
  EXPECT_TRUE(f.hasAttribute("/g", "x"));
  EXPECT_FALSE(f.hasAttribute("/g", "y"));
  EXPECT_FALSE(f.hasAttribute("/nowhere", "x"));
  EXPECT_FALSE(f.hasAttribute("/", "x"));
  EXPECT_TRUE(f.exists("/"));
  EXPECT_TRUE(f.exists("/g/d"));
  EXPECT_FALSE(f.exists("/h/d"));
  fs::remove(path);
}

TEST(Hdf5File, ErrorsNameTheShownFileAndTheDataset) {
  const std::string path = scratch("temp.h5").string();
  {
    Hdf5File f(path, Hdf5File::Mode::create, "fields.h5");
    f.write("/d", std::vector<double>{1.0});
    try {
      f.write("/d", std::vector<double>{2.0});
      ADD_FAILURE();
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("fields.h5: ", 0), 0u) << e.what();
    }
  }
  const Hdf5File f(path, Hdf5File::Mode::read);
  try {
    f.readDoubles("/missing");
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'/missing' is missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(f.readDoubles("/d", 3), std::runtime_error);  // 1 column, not 3
  fs::remove(path);
  std::ofstream(scratch("text.h5")) << "not hdf5";
  EXPECT_FALSE(wetgran::common::isHdf5File(scratch("text.h5").string()));
  EXPECT_THROW(Hdf5File(scratch("text.h5").string(), Hdf5File::Mode::read), std::runtime_error);
  EXPECT_THROW(Hdf5File(scratch("none.h5").string(), Hdf5File::Mode::read), std::runtime_error);
  fs::remove(scratch("text.h5"));
}

// Checksums (issue 17, item 2): a file that carries them is verified on every read,
// also when HDF5 converts the stored type on reading; one without them reads as before.
TEST(Hdf5File, ChecksummedDatasetsVerifyAndOldFilesStillRead) {
  const std::string summed = scratch("summed.h5").string();
  const std::string plain = scratch("plain.h5").string();
  for (const std::string& path : {summed, plain}) {
    Hdf5File f(path, Hdf5File::Mode::create);
    if (path == summed) f.enableChecksums();
    f.write("/u32", std::vector<std::uint32_t>{7, 8, 9});
    f.write("/empty", std::vector<double>{});
    f.writeText("/t", "text \xc3\xa9");
    f.close();
  }
  const Hdf5File s(summed, Hdf5File::Mode::read);
  EXPECT_TRUE(s.hasChecksums());
  EXPECT_EQ(s.readDoubles("/u32"), (std::vector<double>{7, 8, 9}));  // converted, still verified
  EXPECT_EQ(s.readUint32("/u32"), (std::vector<std::uint32_t>{7, 8, 9}));
  EXPECT_TRUE(s.readDoubles("/empty").empty());
  EXPECT_EQ(s.readText("/t"), "text \xc3\xa9");
  const Hdf5File p(plain, Hdf5File::Mode::read);
  EXPECT_FALSE(p.hasChecksums());
  EXPECT_EQ(p.readUint32("/u32"), (std::vector<std::uint32_t>{7, 8, 9}));
  fs::remove(summed);
  fs::remove(plain);
}

// A damaged file can claim any extent: 2^40 rows of a dataset that stores nothing
// would ask for 8 TB (std::bad_alloc, or an out-of-memory kill), and (2^61 + 1) rows of
// three doubles wrap rows * 3 * 8 around to 24 bytes, a buffer H5Dread then overruns
// (found by fuzz_fields_h5, tests/fuzz). Both are refused as corrupt, naming the dataset.
TEST(Hdf5File, ExtentLargerThanTheStoredBytesIsRefused) {
  const std::string path = scratch("claims.h5").string();
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    auto unwritten = [&](const char* name, std::vector<hsize_t> dims) {
      std::vector<hsize_t> chunk(dims.size(), 1);
      chunk[0] = 1024;
      const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
      const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
      H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
      const hid_t set = H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, plist, H5P_DEFAULT);
      EXPECT_GE(set, 0) << name;
      H5Dclose(set);
      H5Pclose(plist);
      H5Sclose(space);
    };
    unwritten("/huge", {hsize_t(1) << 40});
    unwritten("/wraps", {(hsize_t(1) << 61) + 1, 3});
    H5Fclose(file);
  }
  const Hdf5File f(path, Hdf5File::Mode::read, "fields.h5");
  for (const char* name : {"/huge", "/wraps"}) {
    try {
      if (std::string(name) == "/huge") f.readDoubles(name);
      else f.readVec3(name);
      ADD_FAILURE() << name << " was read";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("fields.h5: dataset '" + std::string(name) + "' claims ", 0), 0u) << what;
      EXPECT_NE(what.find("corrupt"), std::string::npos) << what;
    }
  }
  fs::remove(path);
}
