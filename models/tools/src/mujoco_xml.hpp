// Internal to ow::models: MuJoCo 2.2's XML loader keeps the model it last parsed in a global
// (the one mj_saveLastXML writes), so every load of this library holds one lock: two threads
// (a sweep's jobs) never parse at once.
#pragma once

#include <array>
#include <filesystem>
#include <mutex>
#include <string>

#include "ow/models/mjcf_compat.hpp"

namespace ow::models::detail {

/// `value` with all 17 significant digits (an MJCF attribute that round-trips the double)
std::string formatNumber(double value);

/// the lock every mj_loadXML of this library holds
std::mutex& mujocoXmlMutex();

/// mj_loadXML of `xml` standing for the file `path` (a VFS holding it under its own name, so
/// relative files resolve from its folder); null with MuJoCo's reason in `error` on failure. The
/// caller holds mujocoXmlMutex().
MjModelPtr loadFromMemoryLocked(const std::filesystem::path& path, const std::string& xml,
                                std::array<char, 1000>& error);

/// MuJoCo's error text on one line, without trailing blanks
std::string oneLine(std::string text);

/// the root element's tag of the XML file `path` ("" if it does not parse)
std::string rootElement(const std::filesystem::path& path);

}  // namespace ow::models::detail
