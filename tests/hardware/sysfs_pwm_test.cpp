#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "driftless/hal/linux/sysfs_pwm.hpp"
#include "temp_tree.hpp"

namespace driftless::hal::linux_dev {
namespace {

// Laid out like /sys/class/pwm on a Raspberry Pi 5 with the pwm-2chan overlay.
class HardwareSysfsPwm : public ::testing::Test {
 protected:
  void SetUp() override {
    tree.mkdir("devices/platform/1f00098000.pwm");
    tree.write("class/pwm/pwmchip0/npwm", "2\n");
    tree.write("class/pwm/pwmchip0/export", "");
    tree.write("class/pwm/pwmchip0/unexport", "");
    std::filesystem::create_directory_symlink("../../../devices/platform/1f00098000.pwm", tree.path("class/pwm/pwmchip0/device"));
    tree.write("class/pwm/pwmchip4/npwm", "1\n");
  }
  void make_channel(int channel, const std::string& polarity = "normal") const {
    const std::string dir = "class/pwm/pwmchip0/pwm" + std::to_string(channel) + "/";
    tree.write(dir + "period", "0\n");
    tree.write(dir + "duty_cycle", "0\n");
    tree.write(dir + "enable", "0\n");
    tree.write(dir + "polarity", polarity + "\n");
  }
  std::string attr(int channel, const std::string& name) const {
    return tree.read("class/pwm/pwmchip0/pwm" + std::to_string(channel) + "/" + name);
  }
  std::string class_root() const { return tree.path("class/pwm").string(); }
  test::TempTree tree;
};

TEST_F(HardwareSysfsPwm, ChipFoundByEntryNumberOrDeviceName) {
  std::string error;
  const std::string expected = (tree.path("class/pwm") / "pwmchip0").string();
  EXPECT_EQ(resolve_pwm_chip("pwmchip0", error, class_root()), expected);
  EXPECT_EQ(resolve_pwm_chip("0", error, class_root()), expected);
  EXPECT_EQ(resolve_pwm_chip("1f00098000.pwm", error, class_root()), expected);
  EXPECT_TRUE(error.empty()) << error;
  EXPECT_EQ(resolve_pwm_chip("pwmchip9", error, class_root()), "");
  EXPECT_NE(error.find("pwmchip0 (1f00098000.pwm), 2 channels"), std::string::npos) << error;
  EXPECT_NE(error.find("pwmchip4"), std::string::npos) << error;
}

TEST_F(HardwareSysfsPwm, ExportedChannelTakesPeriodPulseAndEnable) {
  make_channel(1);
  std::string error;
  {
    auto pwm = SysfsPwm::open("pwmchip0", 1, error, class_root());
    ASSERT_NE(pwm, nullptr) << error;
    EXPECT_EQ(tree.read("class/pwm/pwmchip0/export"), "");  // already exported: left alone
    EXPECT_EQ(pwm->set_period_ns(20'000'000), PwmStatus::ok);
    EXPECT_EQ(pwm->set_pulse_ns(1'500'000), PwmStatus::ok);
    EXPECT_EQ(pwm->set_enabled(true), PwmStatus::ok);
    EXPECT_EQ(attr(1, "period"), "20000000");
    EXPECT_EQ(attr(1, "duty_cycle"), "1500000");
    EXPECT_EQ(attr(1, "enable"), "1");
    EXPECT_EQ(pwm->applied_pulse_ns(), 1'500'000U);
    EXPECT_EQ(pwm->set_pulse_ns(25'000'000), PwmStatus::out_of_range);
    EXPECT_EQ(attr(1, "duty_cycle"), "1500000");
  }
  EXPECT_EQ(attr(1, "enable"), "0");  // closing holds the line low
  EXPECT_EQ(tree.read("class/pwm/pwmchip0/unexport"), "");
}

TEST_F(HardwareSysfsPwm, ShorterPeriodThanThePulseClearsThePulseFirst) {
  make_channel(0);
  std::string error;
  auto pwm = SysfsPwm::open("pwmchip0", 0, error, class_root());
  ASSERT_NE(pwm, nullptr) << error;
  ASSERT_EQ(pwm->set_period_ns(20'000'000), PwmStatus::ok);
  ASSERT_EQ(pwm->set_pulse_ns(2'000'000), PwmStatus::ok);
  EXPECT_EQ(pwm->set_period_ns(1'000'000), PwmStatus::ok);
  EXPECT_EQ(attr(0, "duty_cycle"), "0");
  EXPECT_EQ(attr(0, "period"), "1000000");
  EXPECT_EQ(pwm->set_period_ns(0), PwmStatus::out_of_range);
}

TEST_F(HardwareSysfsPwm, UnexportedChannelIsExportedWaitedForAndUnexported) {
  std::string error;
  // Plays the kernel: the channel directory appears a little after "0" lands in export.
  std::thread kernel([this] {
    for (int i = 0; i < 200 && tree.read("class/pwm/pwmchip0/export") != "0"; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    make_channel(0);
  });
  {
    auto pwm = SysfsPwm::open("pwmchip0", 0, error, class_root());
    kernel.join();
    ASSERT_NE(pwm, nullptr) << error;
    EXPECT_EQ(tree.read("class/pwm/pwmchip0/export"), "0");
  }
  EXPECT_EQ(tree.read("class/pwm/pwmchip0/unexport"), "0");
}

TEST_F(HardwareSysfsPwm, ChannelThatNeverAppearsIsAnError) {
  std::string error;
  EXPECT_EQ(SysfsPwm::open("pwmchip0", 1, error, class_root(), 50'000'000), nullptr);
  EXPECT_NE(error.find("never appeared"), std::string::npos) << error;
}

TEST_F(HardwareSysfsPwm, ChannelBeyondNpwmIsRefused) {
  std::string error;
  EXPECT_EQ(SysfsPwm::open("pwmchip0", 2, error, class_root()), nullptr);
  EXPECT_NE(error.find("has 2 channels"), std::string::npos) << error;
}

TEST_F(HardwareSysfsPwm, InversedPolarityIsSetBackToNormal) {
  make_channel(1, "inversed");
  std::string error;
  auto pwm = SysfsPwm::open("pwmchip0", 1, error, class_root());
  ASSERT_NE(pwm, nullptr) << error;
  EXPECT_EQ(attr(1, "polarity"), "normal");
}

TEST_F(HardwareSysfsPwm, EmptyChipNameSaysWhichSettingIsMissing) {
  std::string error;
  EXPECT_EQ(SysfsPwm::open("", 0, error, class_root()), nullptr);
  EXPECT_NE(error.find("sysfs_pwm_chip"), std::string::npos) << error;
}

}  // namespace
}  // namespace driftless::hal::linux_dev
