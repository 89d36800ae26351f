/*---------------------------------------------------------------------------*\
  liggghts-mcg: drag models of the DEM-CFD coupling (run-time selectable).
  GPL-2.0-or-later.

  couplingProperties:
      dragModel  gidaspow;     // or diFelice; an unknown name lists the valid ones

  Each law is one file pair (<name>Drag.H/.C) that registers itself in the run-time
  selection table, with its formula in physics/drag.h and its unit test.
  A model gives the coefficient K of the drag F = K (u_f - v) on one entity, from its
  regular volume V_g, its primary diameter d_p and the cell's void fraction: volume-based CG
  scaling, beta(d_p) and l^3 times the primary particle's force (physics/drag.h).
\*---------------------------------------------------------------------------*/
#ifndef mcgDragModel_H
#define mcgDragModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace mcg
{

class dragModel
{
public:
    TypeName("dragModel");

    declareRunTimeSelectionTable
    (
        autoPtr, dragModel, dictionary, (const dictionary& dict), (dict)
    );

    dragModel(const dictionary&) {}
    static autoPtr<dragModel> New(const dictionary& dict);
    virtual ~dragModel() = default;

    //- K [kg/s]: grain of regular volume Vg, primary diameter dp, void fraction eps, fluid
    //  density rho and dynamic viscosity mu, relative speed urel
    virtual scalar K
    (
        scalar Vg, scalar dp, scalar eps, scalar rho, scalar mu, scalar urel
    ) const = 0;
};


} // namespace mcg
} // namespace Foam

#endif
