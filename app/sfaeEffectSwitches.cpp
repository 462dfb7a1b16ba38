#include "sfaeEffectSwitches.h"

#include "sfaeFacePipeline.h"

namespace sfae::app
{

void EffectSwitches::addTo(CLI::App* cmd)
{
  cmd->add_flag("--no-furrows", noFurrows, "switch the furrow filter off");
  cmd->add_flag("--no-wrinkles", noWrinkles, "switch the wrinkle filter off");
  cmd->add_flag("--no-auxiliary", noAuxiliary, "switch the auxiliary deformations off");
}

void EffectSwitches::applyTo(FacePipeline& pipeline) const
{
  pipeline.setFurrowsEnabled(!noFurrows);
  pipeline.setWrinklesEnabled(!noWrinkles);
  pipeline.setAuxiliaryEnabled(!noAuxiliary);
}

} // namespace sfae::app
