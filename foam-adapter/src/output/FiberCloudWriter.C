/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberCloudWriter.H"
#include "CloudRestart.H"
#include "CoreCloud.H"
#include "ProcessorLists.H"
#include "SegmentStateTransfer.H"
#include "PeriodicImages.H"
#include "IOField.H"
#include "IOdictionary.H"
#include "passiveParticleCloud.H"
#include "OStringStream.H"

#include <algorithm>
#include <cstdio>
#include <string>

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// Numbers of a time-series row sent to the master: the fibre, the end-to-end
// vector, length error, largest bend and twist, sub-steps, centre, largest
// tension and bending moment, elastoviscous number
const label rowValues = 22;

vector toVector(const double v[3])
{
    return vector(v[0], v[1], v[2]);
}

// The printf conversion of a tab and a double that gives what `os << tab << v`
// writes on a stream with these flags (its precision taken as the `*`): a
// double in scientific, fixed or neither floatfield is %e, %f or %g in the C
// locale, which OpenFOAM does not change. nullptr for any other flag that
// changes how numbers look (showpos, uppercase, hexfloat, ...): the stream
// then writes the row itself.
const char* tabbedDoubleFormat(const std::ios_base::fmtflags flags)
{
    const std::ios_base::fmtflags neutral =
        std::ios_base::left | std::ios_base::right | std::ios_base::dec
      | std::ios_base::skipws | std::ios_base::floatfield;
    if ((flags & ~neutral) != std::ios_base::fmtflags(0))
    {
        return nullptr;
    }
    const std::ios_base::fmtflags field = flags & std::ios_base::floatfield;
    if (field == std::ios_base::scientific)
    {
        return "\t%.*e";
    }
    if (field == std::ios_base::fixed)
    {
        return "\t%.*f";
    }
    return field == std::ios_base::fmtflags(0) ? "\t%.*g" : nullptr;
}

void appendFormatted
(
    std::string& row,
    const char* format,
    const int precision,
    const double v
)
{
    char buf[64];
    const int n = std::snprintf(buf, sizeof(buf), format, precision, v);
    if (n < 0)
    {
        return;
    }
    if (size_t(n) < sizeof(buf))
    {
        row.append(buf, size_t(n));
        return;
    }
    // Longer than the buffer (a large precision, or %f of a large value)
    const size_t start = row.size();
    row.resize(start + size_t(n) + 1);
    std::snprintf(&row[start], size_t(n) + 1, format, precision, v);
    row.resize(start + size_t(n));
}

void appendTabbed(std::string& row, const unsigned long v)
{
    char buf[32];
    const int n = std::snprintf(buf, sizeof(buf), "\t%lu", v);
    row.append(buf, size_t(std::max(0, std::min(n, int(sizeof(buf)) - 1))));
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberCloudWriter::FiberCloudWriter
(
    const fvMesh& mesh,
    const word& name,
    const word& cloudName,
    const dictionary& dict,
    const bool writeVTK,
    const label maxFiberFiles
)
:
    mesh_(mesh),
    cloudName_(cloudName),
    writeVTK_(writeVTK),
    maxFiberFiles_(maxFiberFiles),
    files_(mesh, name, dict),
    fiberFiles_(),
    allFile_(),
    removedFile_(),
    removed_(),
    stuck_(),
    dispersion_(),
    lastFlush_(std::chrono::steady_clock::now()),
    contacts_(false)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCloudWriter::writeSeriesHeader
(
    Ostream& os,
    const bool withFiberColumn
) const
{
    files_.writeCommented(os, "Time");
    if (withFiberColumn)
    {
        files_.writeTabbed(os, "fiber");
    }
    files_.writeTabbed(os, "fiberTime");
    files_.writeTabbed(os, "endToEnd_x");
    files_.writeTabbed(os, "endToEnd_y");
    files_.writeTabbed(os, "endToEnd_z");
    files_.writeTabbed(os, "lengthError");
    files_.writeTabbed(os, "maxBendAngle");
    files_.writeTabbed(os, "maxTwistAngle");
    files_.writeTabbed(os, "substeps");
    files_.writeTabbed(os, "centre_x");
    files_.writeTabbed(os, "centre_y");
    files_.writeTabbed(os, "centre_z");
    files_.writeTabbed(os, "maxTension");
    files_.writeTabbed(os, "maxBendingMoment");
    files_.writeTabbed(os, "elastoviscousNumber");
    for (const char* c : {"S_xx", "S_xy", "S_xz", "S_yy", "S_yz", "S_zz"})
    {
        files_.writeTabbed(os, c);
    }
    if (contacts_)
    {
        files_.writeTabbed(os, "contacts");
        files_.writeTabbed(os, "minGap");
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FiberCloudWriter::writeSeries
(
    const UList<SeriesRow>& localRows,
    const label nFibers,
    const std::vector<FiberSpec>& specs,
    const double fiberTime
)
{
    // Every processor's rows to the master, rowValues numbers a row; the
    // lists kept
    // (a row may be due every step)
    DynamicList<scalar>& mine = seriesValues_;
    mine.clear();
    for (const SeriesRow& row : localRows)
    {
        const fiberfoam_fiber_diagnostics& d = row.diagnostics;
        mine.append(row.fiber);
        mine.append(d.end_to_end[0]);
        mine.append(d.end_to_end[1]);
        mine.append(d.end_to_end[2]);
        mine.append(d.length_error);
        mine.append(d.max_bend_angle);
        mine.append(d.max_twist_angle);
        mine.append(d.substeps);
        for (int c = 0; c < 3; ++c)
        {
            mine.append(d.centre[c]);
        }
        mine.append(d.max_tension);
        mine.append(d.max_bending_moment);
        mine.append(d.elastoviscous_number);
        for (int c = 0; c < 6; ++c)
        {
            mine.append(d.stresslet[c]);
        }
        mine.append(row.contacts);
        mine.append(row.minGap);
    }
    const scalarList gathered = Pstream::parRun() ? onMaster(mine) : scalarList();
    const UList<scalar>& all = Pstream::parRun() ? gathered : mine;
    if (!Pstream::master())
    {
        return;
    }
    DynamicList<SeriesRow>& rows = seriesRows_;
    rows.setSize(all.size()/rowValues);
    forAll(rows, r)
    {
        const scalar* v = &all[rowValues*r];
        SeriesRow& row = rows[r];
        row.fiber = label(v[0]);
        row.diagnostics = fiberfoam_fiber_diagnostics();
        for (int c = 0; c < 3; ++c)
        {
            row.diagnostics.end_to_end[c] = v[1 + c];
        }
        row.diagnostics.length_error = v[4];
        row.diagnostics.max_bend_angle = v[5];
        row.diagnostics.max_twist_angle = v[6];
        row.diagnostics.substeps = uint32_t(v[7]);
        for (int c = 0; c < 3; ++c)
        {
            row.diagnostics.centre[c] = v[8 + c];
        }
        row.diagnostics.max_tension = v[11];
        row.diagnostics.max_bending_moment = v[12];
        row.diagnostics.elastoviscous_number = v[13];
        for (int c = 0; c < 6; ++c)
        {
            row.diagnostics.stresslet[c] = v[14 + c];
        }
        row.contacts = label(v[20]);
        row.minGap = v[21];
    }
    std::sort
    (
        rows.begin(), rows.end(),
        [](const SeriesRow& a, const SeriesRow& b) { return a.fiber < b.fiber; }
    );
    writeSeriesRows(rows, nFibers, specs, fiberTime);
}


void Foam::fiberFoam::FiberCloudWriter::writeSeriesRows
(
    const UList<SeriesRow>& rows,
    const label nFibers,
    const std::vector<FiberSpec>& specs,
    const double fiberTime
)
{
    if (!Pstream::master() || !files_.writeToFile())
    {
        return;
    }

    const bool perFiber = nFibers <= maxFiberFiles_;

    if (!perFiber && !allFile_.valid())
    {
        allFile_ = files_.createFile("fibers");
        files_.writeHeader(allFile_(), "Fibre time series");
        files_.writeHeaderValue(allFile_(), "fibres", nFibers);
        writeSeriesHeader(allFile_(), true);
    }
    if (perFiber && fiberFiles_.size() != nFibers)
    {
        fiberFiles_.setSize(nFibers);
    }

    // A row may be due for every fibre every step: it is formatted into a
    // buffer (rowText_) with snprintf, as the file's stream would format it,
    // and the time column once per call (for the files' format: they are
    // all made by files_ alike)
    std::string& text = rowText_;
    std::ios_base::fmtflags timeFlags = std::ios_base::fmtflags(0);
    int timePrecision = 0;
    std::string timeText;
    for (const SeriesRow& row : rows)
    {
        const label fi = row.fiber;
        const fiberfoam_fiber_diagnostics& d = row.diagnostics;

        OFstream* osPtr = nullptr;
        if (perFiber)
        {
            if (!fiberFiles_.set(fi))
            {
                autoPtr<OFstream> f = files_.createFile("fiber" + Foam::name(fi));
                files_.writeHeader(f(), "Fibre " + Foam::name(fi) + " time series");
                files_.writeHeaderValue(f(), "name", specs[fi].name);
                writeSeriesHeader(f(), false);
                fiberFiles_.set(fi, f.ptr());
            }
            osPtr = &fiberFiles_[fi];
        }
        else
        {
            osPtr = &allFile_();
        }

        // The columns after the time (and the fibre)
        const double values[] =
        {
            fiberTime, d.end_to_end[0], d.end_to_end[1], d.end_to_end[2],
            d.length_error, d.max_bend_angle, d.max_twist_angle
        };
        // and after the sub-steps
        const double after[] =
        {
            d.centre[0], d.centre[1], d.centre[2], d.max_tension,
            d.max_bending_moment, d.elastoviscous_number,
            d.stresslet[0], d.stresslet[1], d.stresslet[2], d.stresslet[3],
            d.stresslet[4], d.stresslet[5]
        };

        OFstream& os = *osPtr;
        std::ostream& stream = os.stdStream();
        const char* format = tabbedDoubleFormat(stream.flags());
        if (!format)
        {
            files_.writeCurrentTime(os);
            if (!perFiber)
            {
                os  << tab << fi;
            }
            for (const double v : values)
            {
                os  << tab << v;
            }
            os  << tab << d.substeps;
            for (const double v : after)
            {
                os  << tab << v;
            }
            if (contacts_)
            {
                os  << tab << row.contacts << tab << row.minGap;
            }
            os  << nl;
            continue;
        }
        const int precision = int(stream.precision());
        if
        (
            timeText.empty() || timeFlags != stream.flags()
         || timePrecision != precision
        )
        {
            OStringStream column;
            column.stdStream().flags(stream.flags());
            column.precision(precision);
            files_.writeCurrentTime(column);
            timeText = column.str();
            timeFlags = stream.flags();
            timePrecision = precision;
        }
        text = timeText;
        if (!perFiber)
        {
            appendTabbed(text, static_cast<unsigned long>(fi));
        }
        for (const double v : values)
        {
            appendFormatted(text, format, precision, v);
        }
        appendTabbed(text, static_cast<unsigned long>(d.substeps));
        for (const double v : after)
        {
            appendFormatted(text, format, precision, v);
        }
        if (contacts_)
        {
            appendTabbed(text, static_cast<unsigned long>(row.contacts));
            appendFormatted(text, format, precision, row.minGap);
        }
        text += '\n';
        stream.write(text.data(), std::streamsize(text.size()));
    }

    // Rows are buffered (no flush per row); the files are flushed when the
    // solver writes, so that they are complete with every time folder (and
    // before a fatal error of the fibres, see FiberCoupling), and when the
    // oldest buffered row may be seriesFlushSeconds old, so that a long step
    // of a large case does not keep its rows from the disk
    const std::chrono::duration<double> sinceFlush =
        std::chrono::steady_clock::now() - lastFlush_;
    if (mesh_.time().writeTime() || sinceFlush.count() >= seriesFlushSeconds)
    {
        flushSeries();
    }
}


void Foam::fiberFoam::FiberCloudWriter::flushSeries()
{
    lastFlush_ = std::chrono::steady_clock::now();
    forAll(fiberFiles_, fi)
    {
        if (fiberFiles_.set(fi))
        {
            fiberFiles_[fi].flush();
        }
    }
    if (allFile_.valid())
    {
        allFile_().flush();
    }
}


void Foam::fiberFoam::FiberCloudWriter::recordRemoval
(
    const label fiber,
    const word& fiberName,
    const label segment,
    const point& position,
    const word& patch
)
{
    removed_.append(fiber);

    if (!Pstream::master() || !files_.writeToFile())
    {
        return;
    }
    if (!removedFile_.valid())
    {
        removedFile_ = files_.createFile("escaped");
        files_.writeHeader(removedFile_(), "Fibres that left the mesh");
        files_.writeCommented(removedFile_(), "Time");
        files_.writeTabbed(removedFile_(), "fiber");
        files_.writeTabbed(removedFile_(), "name");
        files_.writeTabbed(removedFile_(), "patch");
        files_.writeTabbed(removedFile_(), "segment");
        files_.writeTabbed(removedFile_(), "position");
        removedFile_() << endl;
    }
    files_.writeCurrentTime(removedFile_());
    removedFile_()
        << tab << fiber << tab << fiberName << tab << patch << tab << segment
        << tab << position << endl;
}


void Foam::fiberFoam::FiberCloudWriter::writeCloud
(
    const std::vector<fiberfoam_segment_state>& states,
    const labelUList& cells,
    const PeriodicImages& images,
    const double fiberTime,
    const std::vector<FiberSpec>& specs,
    const label dictionaryFibers,
    const bool initial,
    const dictionary& extraProperties
)
{
    passiveParticleCloud cloud(mesh_, cloudName_, IDLList<passiveParticle>());

    label np = 0;
    forAll(cells, i)
    {
        if (cells[i] >= 0)
        {
            ++np;
        }
    }

    IOField<label> fiberId(cloud.fieldIOobject("fiberId", IOobject::NO_READ), np);
    IOField<label> segmentIndex
    (
        cloud.fieldIOobject("segmentIndex", IOobject::NO_READ), np
    );
    IOField<scalar> diameter(cloud.fieldIOobject("diameter", IOobject::NO_READ), np);
    IOField<scalar> length(cloud.fieldIOobject("length", IOobject::NO_READ), np);
    IOField<scalar> bendAngle
    (
        cloud.fieldIOobject("bendAngle", IOobject::NO_READ), np
    );
    IOField<scalar> twistAngle
    (
        cloud.fieldIOobject("twistAngle", IOobject::NO_READ), np
    );
    IOField<scalar> tension(cloud.fieldIOobject("tension", IOobject::NO_READ), np);
    IOField<scalar> bendingMoment
    (
        cloud.fieldIOobject("bendingMoment", IOobject::NO_READ), np
    );
    IOField<vector> velocity(cloud.fieldIOobject("velocity", IOobject::NO_READ), np);
    IOField<vector> angularVelocity
    (
        cloud.fieldIOobject("angularVelocity", IOobject::NO_READ), np
    );
    IOField<tensor> orientation
    (
        cloud.fieldIOobject("orientation", IOobject::NO_READ), np
    );
    IOField<vector> unwrappedCentre
    (
        cloud.fieldIOobject("unwrappedCentre", IOobject::NO_READ), np
    );

    // The particles sit at the segment centres' images in the mesh (cells[i]
    // is the image's cell); unwrappedCentre keeps the fibres whole
    label k = 0;
    forAll(cells, i)
    {
        if (cells[i] < 0)
        {
            continue;
        }
        const fiberfoam_segment_state& s = states[i];
        const point centre = toVector(s.position);
        cloud.addParticle
        (
            new passiveParticle(mesh_, images.image(centre), cells[i])
        );
        unwrappedCentre[k] = centre;
        fiberId[k] = label(s.fiber);
        segmentIndex[k] = label(s.segment);
        diameter[k] = s.diameter;
        length[k] = s.length;
        bendAngle[k] = s.bend_angle;
        twistAngle[k] = s.twist_angle;
        tension[k] = s.tension;
        bendingMoment[k] = s.bending_moment;
        velocity[k] = toVector(s.velocity);
        angularVelocity[k] = toVector(s.angular_velocity);
        const double* f = s.frame;
        orientation[k] =
            tensor(f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8]);
        ++k;
    }

    const bool valid = np > 0;
    cloud.write();
    fiberId.write(valid);
    segmentIndex.write(valid);
    diameter.write(valid);
    length.write(valid);
    bendAngle.write(valid);
    twistAngle.write(valid);
    tension.write(valid);
    bendingMoment.write(valid);
    velocity.write(valid);
    angularVelocity.write(valid);
    orientation.write(valid);
    unwrappedCentre.write(valid);

    // For restarts: the fibre time and the removed fibres
    IOdictionary props
    (
        IOobject
        (
            restartPropertiesName,
            mesh_.time().timeName(),
            restartPropertiesLocal(cloudName_),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    props.add("fiberTime", fiberTime);
    props.add("removedFibers", removed_);
    if (!stuck_.empty())
    {
        props.add("stuckFibers", stuck_);
    }
    if (!dispersion_.empty())
    {
        props.add("dispersionState", dispersion_);
    }
    // What a restart compares the dictionary with: the fibres of the run
    // that wrote this, and whether it had taken a step
    props.add("fibers", dictionaryFibers);
    props.add("initial", initial);
    for (const entry& e : extraProperties)
    {
        props.add(e.clone(props).ptr());
    }
    writeFiberRecord
    (
        mesh_, cloudName_,
        std::vector<FiberSpec>(specs.begin(), specs.begin() + dictionaryFibers)
    );
    // ASCII whatever the writeFormat: a small dictionary, and an empty list
    // written in binary inside a dictionary does not read back in v1912
    props.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );
}


void Foam::fiberFoam::FiberCloudWriter::writeVTK
(
    const CoreCloud& cloud,
    const std::vector<fiberfoam_segment_state>& states,
    const std::vector<label>& globalOf,
    const FiberDictionary& config
)
{
    const fileName dir(mesh_.time().globalPath()/"VTK"/cloudName_);
    // The series' time: the solver's, or under a steady solver (whose time
    // counts iterations) the fibres' physical time
    const double seriesTime =
        config.steady() ? cloud.time() : mesh_.time().value();
    if (!Pstream::parRun())
    {
        // The core's own cloud, labelled with the fibres' indices, when it
        // holds them in their order (always, unless fibres were injected
        // into the places of removed ones)
        std::vector<size_t> labels(globalOf.size(), 0);
        bool ordered = true;
        label last = -1;
        for (size_t lf = 0; lf < globalOf.size(); ++lf)
        {
            if (globalOf[lf] >= 0)
            {
                ordered = ordered && globalOf[lf] > last;
                last = globalOf[lf];
                labels[lf] = size_t(globalOf[lf]);
            }
        }
        if (ordered)
        {
            cloud.writeVTK(dir, cloudName_, seriesTime, labels);
            return;
        }
    }

    // Every processor's fibres to the master, which builds them in a
    // scratch cloud in the order of their indices (so that the file is the
    // serial run's) and writes the polylines whole, labelled with them
    DynamicList<scalar> mine;
    for (const fiberfoam_segment_state& st : states)
    {
        packState(st, mine);
    }
    const scalarList all = onMaster(mine);
    if (!Pstream::master())
    {
        return;
    }

    const std::vector<FiberSpec>& specs = config.fibers();
    std::map<label, std::vector<fiberfoam_segment_state>> fibers;
    for (label i = 0; i < all.size(); i += segmentStateValues)
    {
        const fiberfoam_segment_state s = unpackState(&all[i]);
        fibers[label(s.fiber)].push_back(s);
    }
    CoreCloud whole(config.cloudParams());
    std::vector<size_t> labels;
    labels.reserve(fibers.size());
    for (auto& entry : fibers)
    {
        const label fi = entry.first;
        std::vector<fiberfoam_segment_state>& segs = entry.second;
        const size_t index = whole.addFiber
        (
            specs[size_t(fi)].params, "fiberfoam_cloud_add_fiber", nullptr
        );
        for (fiberfoam_segment_state& s : segs)
        {
            s.fiber = index;
        }
        whole.restoreFiber(index, segs, "fiberfoam_cloud_restore_fiber");
        labels.push_back(size_t(fi));
    }
    whole.setTime(cloud.time());
    whole.writeVTK(dir, cloudName_, seriesTime, labels);
}


// ************************************************************************* //
