/* liggghts-mcg: what a new entity inherits of a per-atom property.
 *
 * Pure C++. When an entity is refined into children, or two are bundled into one grain,
 * each per-atom property (a fix property/atom of one or more columns) of the new entity
 * follows one of four rules:
 *
 *  Intensive (temperature, a coating mass fraction, a record per primary particle; the
 *    default): a child copies its parent's value, a merged grain takes the mass-weighted
 *    mean of its partners' values.
 *  Extensive (a heat flux or source, a force: a value that adds up over the atoms): a child
 *    gets its mass share m_child / m_parent of its parent's value, a merged grain the sum of
 *    its partners' values. Children of masses that add up to the parent's carry values that
 *    add up to the parent's (to rounding).
 *  State (a discrete flag, such as the side of a massflow plane an atom was last seen on):
 *    a child copies it; a merged grain keeps it when both partners agree, and otherwise gets
 *    the property's default (a mean of two flags is no flag).
 *  Reset (bookkeeping of the old entity's contacts or neighbours, recomputed by its owner):
 *    the new entity keeps the property's default for a new atom.
 *
 * Which property follows which rule is decided once, by ID (InheritRules): the rules of
 * LIGGGHTS' own properties, plus the IDs a user declares extensive.
 */
#ifndef MCG_INHERIT_H
#define MCG_INHERIT_H

#include <algorithm>
#include <string>
#include <vector>

namespace mcg {

enum class Inherit { Intensive, Extensive, State, Reset };

inline const char *inherit_name(Inherit k)
{
  switch (k) {
    case Inherit::Intensive: return "intensive";
    case Inherit::Extensive: return "extensive";
    case Inherit::State: return "state";
    case Inherit::Reset: return "reset";
  }
  return "?";
}

/* the n values of one property of a child. out holds the property's default for a new atom
   on entry; m_child and m_parent are the masses */
inline void inherit_child(Inherit k, const double *parent, double m_child, double m_parent, double *out, int n)
{
  switch (k) {
    case Inherit::Intensive:
    case Inherit::State:
      for (int c = 0; c < n; ++c) out[c] = parent[c];
      break;
    case Inherit::Extensive: {
      const double f = m_child / m_parent;
      for (int c = 0; c < n; ++c) out[c] = f * parent[c];
      break;
    }
    case Inherit::Reset:
      break;
  }
}

/* the n values of one property of the grain merged from partners a and b (masses ma, mb).
   out holds the property's default for a new atom on entry */
inline void inherit_merged(Inherit k, const double *a, const double *b, double ma, double mb, double *out, int n)
{
  switch (k) {
    case Inherit::Intensive: {
      const double wa = ma / (ma + mb), wb = 1.0 - wa;
      for (int c = 0; c < n; ++c) out[c] = wa * a[c] + wb * b[c];
      break;
    }
    case Inherit::Extensive:
      for (int c = 0; c < n; ++c) out[c] = a[c] + b[c];
      break;
    case Inherit::State:
      if (std::equal(a, a + n, b))
        for (int c = 0; c < n; ++c) out[c] = a[c];
      break;
    case Inherit::Reset:
      break;
  }
}

/* the rule of each property, by its ID */
struct InheritRules {
  std::vector<std::string> reset;         // IDs
  std::vector<std::string> reset_prefix;  // IDs that start with one of these
  std::vector<std::string> extensive;     // LIGGGHTS' own extensive properties
  std::vector<std::string> state;
  std::vector<std::string> user_extensive;  // declared by the user (fix mcg/factor 'extensive')

  static bool has(const std::vector<std::string> &v, const std::string &id)
  {
    return std::find(v.begin(), v.end(), id) != v.end();
  }

  /* internal: the owner marked the property as its own bookkeeping */
  Inherit classify(const std::string &id, bool internal = false) const
  {
    if (internal || has(reset, id)) return Inherit::Reset;
    for (const std::string &p : reset_prefix)
      if (id.compare(0, p.size(), p) == 0) return Inherit::Reset;
    if (has(user_extensive, id) || has(extensive, id)) return Inherit::Extensive;
    if (has(state, id)) return Inherit::State;
    return Inherit::Intensive;
  }

  // --- the properties LIGGGHTS' fixes create under IDs derived from their own ID
  // fix wall/gran ID: the tangential history of the contact with a primitive wall, and the
  // wall force of the last step (store_force yes)
  void add_wall(const std::string &wall_id)
  {
    reset.push_back("history_" + wall_id);
    reset.push_back("force_" + wall_id);
  }
  // fix massflow/mesh ID: the side of the mesh an atom was last seen on, or counted
  void add_massflow(const std::string &id) { state.push_back("massflow_" + id); }
  // fix massflow/mesh/sieve ID: the triangle an atom is held by, or the sieve's decision
  void add_sieve(const std::string &id) { reset.push_back("massflowSieve_" + id); }
  // fix transportequation/scalar: with a capacity the quantity advances by
  // (flux + source) dt / (m c), so flux and source are per-atom powers (extensive);
  // without one they are rates of the quantity itself (intensive)
  void add_transport(const std::string &flux, const std::string &source, bool has_capacity)
  {
    if (!has_capacity) return;
    extensive.push_back(flux);
    extensive.push_back(source);
  }
};

/* LIGGGHTS 3.8's properties of fixed ID */
inline InheritRules liggghts_rules()
{
  InheritRules r;
  // fix neighlist/mesh: mesh neighbours per atom (an int in the bits of a double), counted
  // afresh at every neighbour build; it sizes the atom's mesh contact history
  r.reset_prefix.push_back("n_neighs_mesh_");
  // fix insert/stream: the insertion path of an atom still being inserted (a copy would move
  // every child along its parent's path), and the template it was inserted from
  // contactproperty/atom: neighbours per atom, counted every step;
  // fix heat/gran and heat/gran/conduction: contact data, zeroed and summed every step
  r.reset = {"release_fix_insert_stream", "insertion_template_", "nneighs_full", "directionalHeatFlux",
             "contactAreaConduction", "nContactsConduction", "wallHeattransferCoeff", "wallTemp"};
  // CFD coupling (fix cfd/coupling/force, cfd/coupling/convection): force, torque and heat
  // flux per particle, held between two couplings
  r.extensive = {"dragforce", "hdtorque", "convectiveHeatFlux", "radiativeHeatFlux"};
  return r;
}

}  // namespace mcg

#endif
