// Where SFAE's editable data (model parameters, calibration, visemes, expressions) is found.
#pragma once

#include <string>

namespace sfae
{

/// The data folder: $SFAE_DATA_DIR when set, else the source tree's data/ (compiled in).
std::string dataDirectory();

/// dataDirectory() + "/" + name.
std::string dataFile(const std::string& name);

} // namespace sfae
