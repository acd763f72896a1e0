/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::InjectionSite

Description
    Where an injector puts its fibres, and how a point is drawn there:

    - patch: uniform over the patch's area. The patch's faces of every
      processor are gathered on every processor once, in an order that does
      not depend on the decomposition (by face centre), each cut into the
      triangles from its centre to its edges; a point is a triangle drawn
      in proportion to its area, then a uniform point in it. The face's
      inward normal comes with the point (the fibre is put just inside).
    - box: uniform in the box ((min) (max)).
    - cellZone: uniform in the zone's volume: a uniform point in the zone's
      bounding box, kept when it lies in a cell of the zone (decided by the
      processor holding it: FiberFit).

    Every processor draws the same points from the same numbers; nothing is
    drawn per processor.

SourceFiles
    InjectionSite.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_InjectionSite_H
#define fiberFoam_InjectionSite_H

#include "fvMesh.H"
#include "volFields.H"
#include "boundBox.H"
#include "InjectionRandom.H"

namespace Foam
{
namespace fiberFoam
{

class InjectionSite
{
public:

    enum class Type { patch, box, cellZone };

    //- A drawn point: the point, its face of the patch (canonical index,
    //  -1 for box and cellZone) and the face's inward unit normal
    struct Point
    {
        point p;
        label face;
        vector inward;
    };

private:

    const fvMesh& mesh_;
    Type type_;
    word where_;

    // patch
        label patchi_;
        //- Triangles (3 points each) in the canonical order, the cumulative
        //  area up to and including each, and the face each belongs to
        List<point> triangles_;
        scalarList cumulative_;
        labelList triangleFace_;
        //- Per canonical face: its inward unit normal, and its index in the
        //  patch on this processor (-1: another processor's)
        List<vector> inward_;
        labelList localFace_;

    // box, cellZone: the box the points are drawn in
        boundBox box_;

    // cellZone
        label zonei_;
        boolList inZone_;
        label zoneCells_;

    //- Area (patch) or volume (box, cellZone's cells) of the site
    scalar measure_;


    void readPatch(const dictionary& dict);
    void readBox(const dictionary& dict);
    void readCellZone(const dictionary& dict);


public:

    //- From an injector's dictionary (type, and patch, box or cellZone).
    //  Collective
    InjectionSite(const fvMesh& mesh, const dictionary& dict);

    Type type() const { return type_; }

    //- One point, from three uniform numbers of the stream
    Point draw(InjectionStream& stream) const;

    //- Per canonical face of the patch U there (the boundary value, from
    //  the processor holding the face). Collective
    List<vector> faceVelocities(const volVectorField& U) const;

    //- Whether a cell of this processor is in the cellZone
    bool inZone(const label celli) const
    {
        return zonei_ >= 0 && celli >= 0 && inZone_[celli];
    }

    //- In words, for the log
    string describe() const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
