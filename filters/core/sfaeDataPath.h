// Where SFAE's editable data (model parameters, calibration, visemes, expressions) is found.
#pragma once

#include <string>

namespace sfae
{

/// The data folder: $SFAE_DATA_DIR when set, else the source tree's data/ while it exists (a
/// build tree), else the installed copy (<prefix>/share/sfae/data). Both paths are compiled in.
std::string dataDirectory();

/// dataDirectory() + "/" + name.
std::string dataFile(const std::string& name);

} // namespace sfae
