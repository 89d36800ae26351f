/* liggghts-mcg: keyword-valued contact-model settings.  GPL-2.0-or-later, as LIGGGHTS.

   LIGGGHTS 3.8's Settings parses keyword/value options of contact models and has an
   EnumSetting class, but registers only on/off, yes/no and double settings. This adds
   enumerated ones ("scaling l2|l3|sds|sds-fric|off") without patching the core. */
#ifndef MCG_SETTINGS_H
#define MCG_SETTINGS_H

#include "settings.h"
#include "cg_scaling.h"
#include <map>
#include <string>

namespace LIGGGHTS_MCG {

// the keyword -> setting map of a Settings object (mcg_settings.cpp)
std::map<std::string, Setting *> &settings_map(Settings &s);

/* LIGGGHTS' EnumSetting, whose error for an unknown value also lists the valid ones */
template <typename T>
class ListedEnumSetting : public EnumSetting<T> {
 public:
  explicit ListedEnumSetting(const std::string &name) : EnumSetting<T>(name) {}
  void addOption(const std::string &option, T value)
  {
    EnumSetting<T>::addOption(option, value);
    valid_ += (valid_.empty() ? "" : ", ") + option;
  }
  int parseArguments(char **args)
  {
    const int n = EnumSetting<T>::parseArguments(args);
    if (n < 0) this->error_message += " ('" + this->name + "' takes one of: " + valid_ + ")";
    return n;
  }

 private:
  std::string valid_;
};

/* 'scaling' keyword shared by the CG-aware normal and tangential models: both register the
   same setting, so they always agree on the law */
inline void register_scaling(Settings &s, mcg::Scaling &target)
{
  std::map<std::string, Setting *> &m = settings_map(s);
  const std::string name("scaling");
  if (m.find(name) == m.end()) {
    ListedEnumSetting<mcg::Scaling> *e = new ListedEnumSetting<mcg::Scaling>(name);
    for (const mcg::ScalingLaw &k : mcg::SCALING_LAWS) e->addOption(k.name, k.law);
    e->setDefault("off");
    m[name] = e;
  }
  EnumSetting<mcg::Scaling> *e = dynamic_cast<EnumSetting<mcg::Scaling> *>(m[name]);
  if (e) e->registerTarget(target);
}

/* 'mixing restitution|params' of the normal model: the damping of a mixed-factor contact */
inline void register_mixing(Settings &s, mcg::Mixing &target)
{
  std::map<std::string, Setting *> &m = settings_map(s);
  const std::string name("mixing");
  if (m.find(name) == m.end()) {
    ListedEnumSetting<mcg::Mixing> *e = new ListedEnumSetting<mcg::Mixing>(name);
    e->addOption("restitution", mcg::Mixing::Restitution);
    e->addOption("params", mcg::Mixing::Params);
    e->setDefault("restitution");
    m[name] = e;
  }
  EnumSetting<mcg::Mixing> *e = dynamic_cast<EnumSetting<mcg::Mixing> *>(m[name]);
  if (e) e->registerTarget(target);
}

}  // namespace LIGGGHTS_MCG

#endif
