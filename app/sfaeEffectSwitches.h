// --no-furrows, --no-wrinkles and --no-auxiliary: the switches of the three effect stages that
// the commands which judge or picture a posed face (check, render) share.
#pragma once

#include <CLI/CLI.hpp>

namespace sfae
{
class FacePipeline;
}

namespace sfae::app
{

struct EffectSwitches
{
  bool noFurrows = false, noWrinkles = false, noAuxiliary = false;

  void addTo(CLI::App* cmd);
  /// Switches the pipeline's stages off as asked (they are on by default).
  void applyTo(FacePipeline& pipeline) const;
};

} // namespace sfae::app
