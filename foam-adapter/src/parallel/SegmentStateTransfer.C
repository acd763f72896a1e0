/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SegmentStateTransfer.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::packState
(
    const fiberfoam_segment_state& s,
    DynamicList<scalar>& out
)
{
    out.append(scalar(s.fiber));
    out.append(scalar(s.segment));
    for (int c = 0; c < 3; ++c)
    {
        out.append(s.position[c]);
    }
    for (int c = 0; c < 9; ++c)
    {
        out.append(s.frame[c]);
    }
    for (int c = 0; c < 3; ++c)
    {
        out.append(s.velocity[c]);
    }
    for (int c = 0; c < 3; ++c)
    {
        out.append(s.angular_velocity[c]);
    }
    out.append(s.diameter);
    out.append(s.length);
    out.append(s.bend_angle);
    out.append(s.twist_angle);
    out.append(s.tension);
    out.append(s.bending_moment);
    for (int c = 0; c < 6; ++c)
    {
        out.append(s.stresslet[c]);
    }
}


::fiberfoam_segment_state Foam::fiberFoam::unpackState(const scalar* v)
{
    fiberfoam_segment_state s = fiberfoam_segment_state();
    s.fiber = size_t(label(v[0]));
    s.segment = size_t(label(v[1]));
    for (int c = 0; c < 3; ++c)
    {
        s.position[c] = v[2 + c];
    }
    for (int c = 0; c < 9; ++c)
    {
        s.frame[c] = v[5 + c];
    }
    for (int c = 0; c < 3; ++c)
    {
        s.velocity[c] = v[14 + c];
        s.angular_velocity[c] = v[17 + c];
    }
    s.diameter = v[20];
    s.length = v[21];
    s.bend_angle = v[22];
    s.twist_angle = v[23];
    s.tension = v[24];
    s.bending_moment = v[25];
    for (int c = 0; c < 6; ++c)
    {
        s.stresslet[c] = v[26 + c];
    }
    return s;
}


// ************************************************************************* //
