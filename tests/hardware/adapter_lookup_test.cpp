#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "driftless/hal/linux/i2c_adapter_lookup.hpp"
#include "temp_tree.hpp"

namespace driftless::hal::linux_dev {
namespace {

class HardwareAdapterLookup : public ::testing::Test {
 protected:
  void SetUp() override {
    add("i2c-0", "SMBus stub driver");
    add("i2c-1", "bcm2835 (i2c@7e804000)");
    add("i2c-3", "MCP2221 usb-i2c bridge");
    add("i2c-10", "Synopsys DesignWare I2C adapter");
    add("i2c-11", "Synopsys DesignWare I2C adapter");
    // A client device beside the adapters: never a bus.
    tree.write("bus/i2c/devices/1-0068/name", "mpu6050\n");
  }
  void add(const std::string& entry, const std::string& name) {
    tree.write("bus/i2c/devices/" + entry + "/name", name + "\n");
  }
  test::TempTree tree;
};

TEST_F(HardwareAdapterLookup, ListsOnlyAdaptersSortedByNumber) {
  const auto adapters = list_i2c_adapters(tree.root());
  ASSERT_EQ(adapters.size(), 5U);
  EXPECT_EQ(adapters[0].number, 0);
  EXPECT_EQ(adapters[0].name, "SMBus stub driver");
  EXPECT_EQ(adapters[2].number, 3);
  EXPECT_EQ(adapters[4].number, 11);
}

TEST_F(HardwareAdapterLookup, NumbersAndPathsNeedNoLookup) {
  std::string error;
  EXPECT_EQ(resolve_i2c_bus("1", error, tree.root(), "/dev"), "/dev/i2c-1");
  EXPECT_EQ(resolve_i2c_bus("/dev/i2c-22", error, tree.root(), "/dev"), "/dev/i2c-22");
  EXPECT_TRUE(error.empty());
}

TEST_F(HardwareAdapterLookup, ExactNameThenPrefixFindTheBus) {
  std::string error;
  EXPECT_EQ(resolve_i2c_bus("MCP2221 usb-i2c bridge", error, tree.root(), "/dev"), "/dev/i2c-3");
  EXPECT_EQ(resolve_i2c_bus("bcm2835", error, tree.root(), "/dev"), "/dev/i2c-1");
  EXPECT_EQ(resolve_i2c_bus("SMBus stub", error, tree.root(), "/dev"), "/dev/i2c-0");
  EXPECT_TRUE(error.empty()) << error;
}

TEST_F(HardwareAdapterLookup, AmbiguousNameIsAnErrorListingTheCandidates) {
  std::string error;
  EXPECT_EQ(resolve_i2c_bus("Synopsys DesignWare I2C adapter", error, tree.root(), "/dev"), "");
  EXPECT_NE(error.find("ambiguous"), std::string::npos) << error;
  EXPECT_NE(error.find("i2c-10"), std::string::npos) << error;
  EXPECT_NE(error.find("i2c-11"), std::string::npos) << error;
}

TEST_F(HardwareAdapterLookup, UnknownNameListsWhatIsPresent) {
  std::string error;
  EXPECT_EQ(resolve_i2c_bus("CP2112 SMBus Bridge", error, tree.root(), "/dev"), "");
  EXPECT_NE(error.find("SMBus stub driver"), std::string::npos) << error;
  EXPECT_NE(error.find("dtparam=i2c_arm=on"), std::string::npos) << error;
}

TEST_F(HardwareAdapterLookup, EmptySpecSaysWhatToSet) {
  std::string error;
  EXPECT_EQ(resolve_i2c_bus("", error, tree.root(), "/dev"), "");
  EXPECT_NE(error.find("i2c_bus"), std::string::npos);
}

}  // namespace
}  // namespace driftless::hal::linux_dev
