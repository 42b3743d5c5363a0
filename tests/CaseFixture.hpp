#pragma once
// Test helper: a throw-away case directory with files written from strings.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace sph::test {

class TempCase {
public:
    explicit TempCase(const std::string& tag) {
        std::random_device rd;
        dir_ = std::filesystem::temp_directory_path() /
               ("sphFoam-" + tag + "-" + std::to_string(rd()));
        std::filesystem::create_directories(dir_ / "system");
        std::filesystem::create_directories(dir_ / "constant");
        std::filesystem::create_directories(dir_ / "0");
    }
    ~TempCase() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    TempCase(const TempCase&) = delete;
    TempCase& operator=(const TempCase&) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    std::filesystem::path path(const std::string& rel) const { return dir_ / rel; }

    void write(const std::string& rel, const std::string& text) const {
        std::filesystem::create_directories((dir_ / rel).parent_path());
        std::ofstream(dir_ / rel) << text;
    }

private:
    std::filesystem::path dir_;
};

} // namespace sph::test
