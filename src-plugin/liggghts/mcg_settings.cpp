/* liggghts-mcg: access to the setting map of LIGGGHTS' Settings.  GPL-2.0-or-later.

   Settings keeps its map private and offers no way to register an EnumSetting. The members
   of an explicit template instantiation are exempt from access checking ([temp.spec]), which
   gives a pointer to the private member without changing LIGGGHTS. Confined to this file. */
#include "mcg_settings.h"

namespace {

struct SettingsMapTag {
  typedef std::map<std::string, Setting *> Settings::*type;
  friend type member(SettingsMapTag);
};

// the explicit instantiation names the private member; its friend hands the pointer out
template <typename Tag, typename Tag::type Member>
struct MemberAccess {
  friend typename Tag::type member(Tag) { return Member; }
};
template struct MemberAccess<SettingsMapTag, &Settings::settings>;

}  // namespace

namespace LIGGGHTS_MCG {

std::map<std::string, Setting *> &settings_map(Settings &s)
{
  return s.*member(SettingsMapTag());
}

}  // namespace LIGGGHTS_MCG
