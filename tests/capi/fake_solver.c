/*
 * A fake solver for the fiberfoam C ABI: builds a cloud with two fibres, feeds it an analytic
 * simple shear U = (rate y, 0, 0) in OpenFOAM's conventions (grad(U)_ij = dU_j/dx_i,
 * row-major), checks that the fibres move as the physics says and stay finite, and calls every
 * exported function, also with NULL pointers and wrong lengths, checking the status codes and
 * that the last-error message names the problem.
 *
 * Usage: fake_solver <scratch directory for the VTK files>
 * Exit status 0 when every check passed; the last line of output is "N passed, M failed".
 */
#include "fiberfoam.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int passed = 0;
static int failed = 0;

static void check(int ok, const char *what, int line) {
  if (ok) {
    ++passed;
  } else {
    ++failed;
    printf("FAIL (line %d): %s\n", line, what);
  }
}
#define CHECK(cond) check((cond) ? 1 : 0, #cond, __LINE__)

static const char *status_name(fiberfoam_status s) {
  return fiberfoam_status_description((int)s);
}

static void check_status(fiberfoam_status got, fiberfoam_status expected, const char *call,
                         int line) {
  if (got == expected) {
    ++passed;
  } else {
    ++failed;
    printf("FAIL (line %d): %s returned %d (%s), expected %d (%s)\n", line, call, (int)got,
           status_name(got), (int)expected, status_name(expected));
  }
}
#define STATUS(call, expected) check_status((call), (expected), #call, __LINE__)

static char message[1024];

/* The handle's last error (or the thread's when cloud is NULL), into `message`. */
static const char *last_error(const fiberfoam_cloud *cloud) {
  size_t n = 0;
  fiberfoam_status s = cloud ? fiberfoam_cloud_last_error(cloud, message, sizeof message, &n)
                             : fiberfoam_last_error(message, sizeof message, &n);
  if (s != FIBERFOAM_OK || n != strlen(message)) {
    snprintf(message, sizeof message, "<last_error failed: %d>", (int)s);
  }
  return message;
}

static void check_message(const fiberfoam_cloud *cloud, const char *needle, int line) {
  const char *m = last_error(cloud);
  if (strstr(m, needle)) {
    ++passed;
  } else {
    ++failed;
    printf("FAIL (line %d): last error \"%s\" does not mention \"%s\"\n", line, m, needle);
  }
}
#define MESSAGE(cloud, needle) check_message((cloud), (needle), __LINE__)

static int all_finite(const double *v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!isfinite(v[i])) return 0;
  }
  return 1;
}

/* Simple shear U = (rate y, 0, 0) at the current segment centres. In OpenFOAM's convention
   grad(U)_ij = dU_j/dx_i the only non-zero component is grad(U)_yx = dU_x/dy = rate, which is
   entry 3 (row y, column x) of the row-major tensor. */
static int sample_shear(fiberfoam_cloud *cloud, double rate, size_t n, double *centres,
                        double *velocity, double *grad_u) {
  if (fiberfoam_cloud_segment_centres(cloud, centres, 3 * n) != FIBERFOAM_OK) return 0;
  for (size_t s = 0; s < n; ++s) {
    velocity[3 * s + 0] = rate * centres[3 * s + 1];
    velocity[3 * s + 1] = 0.0;
    velocity[3 * s + 2] = 0.0;
    for (int k = 0; k < 9; ++k) grad_u[9 * s + k] = 0.0;
    grad_u[9 * s + 3] = rate;
  }
  return 1;
}

static fiberfoam_fiber_params fibre(double dx, double dy, double dz, double cx, double cy,
                                    double cz) {
  fiberfoam_fiber_params p;
  memset(&p, 0, sizeof p);
  if (fiberfoam_fiber_params_default(&p) != FIBERFOAM_OK) {
    printf("FAIL: fiberfoam_fiber_params_default\n");
    ++failed;
  }
  p.segments = 4;
  p.length = 1e-3;
  p.diameter = 5e-5;
  p.youngs_modulus = 1e6;
  p.direction[0] = dx;
  p.direction[1] = dy;
  p.direction[2] = dz;
  p.centre[0] = cx;
  p.centre[1] = cy;
  p.centre[2] = cz;
  return p;
}

static void test_version_and_descriptions(void) {
  char expected[64];
  snprintf(expected, sizeof expected, "%d.%d.%d", FIBERFOAM_VERSION_MAJOR,
           FIBERFOAM_VERSION_MINOR, FIBERFOAM_VERSION_PATCH);
  CHECK(fiberfoam_version() != NULL);
  CHECK(strcmp(fiberfoam_version(), expected) == 0);
  for (int code = FIBERFOAM_OK; code <= FIBERFOAM_OUT_OF_MEMORY; ++code) {
    const char *d = fiberfoam_status_description(code);
    CHECK(d != NULL && d[0] != '\0' && strcmp(d, "unknown status code") != 0);
  }
  CHECK(strcmp(fiberfoam_status_description(42), "unknown status code") == 0);
  CHECK(strcmp(fiberfoam_status_description(-1), "unknown status code") == 0);
  CHECK(FIBERFOAM_INERTIAL_DRAG_OFF == 0 && FIBERFOAM_INERTIAL_DRAG_ON == 1 &&
        FIBERFOAM_INERTIAL_DRAG_AUTO == 2);
  CHECK(FIBERFOAM_CONSTRAINT_FREE == 0 && FIBERFOAM_CONSTRAINT_CLAMPED == 1 &&
        FIBERFOAM_CONSTRAINT_PINNED_START == 2 && FIBERFOAM_CONSTRAINT_PINNED_END == 3);
}

static void test_parameters(void) {
  fiberfoam_cloud_params cp;
  fiberfoam_fiber_params fp;
  STATUS(fiberfoam_cloud_params_default(NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(NULL, "params_out");
  STATUS(fiberfoam_fiber_params_default(NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(NULL, "params_out");
  STATUS(fiberfoam_cloud_params_default(&cp), FIBERFOAM_OK);
  CHECK(cp.viscosity == 1.0 && cp.fluid_density == 1000.0 && cp.inertia == 1);
  CHECK(cp.inertial_drag == FIBERFOAM_INERTIAL_DRAG_OFF && cp.drag_coefficient == 1.0);
  CHECK(cp.auto_reynolds == 0.1 && cp.twisting == 1 && cp.gravity == 0);
  CHECK(cp.automatic_substepping == 1 && cp.substep_safety == 0.5);
  CHECK(cp.max_substeps == 10000000u && cp.regularisation == 1e-12 && cp.threads == 1u);
  CHECK(cp.hydrodynamics == FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY);
  CHECK(cp.bending == FIBERFOAM_BENDING_IMPLICIT);
  CHECK(cp.time_integration == FIBERFOAM_TIME_INTEGRATION_EULER);
  STATUS(fiberfoam_fiber_params_default(&fp), FIBERFOAM_OK);
  CHECK(fp.has_initial_shape == 0 && fp.initial_curvature_radius == 0.0);
  CHECK(fp.density == 1380.0 && fp.youngs_modulus == 2e9 && fp.has_shear_modulus == 0);
  CHECK(fp.curvature_radius == 0.0 && fp.constraint == FIBERFOAM_CONSTRAINT_FREE);
  CHECK(fp.direction[0] == 1.0 && fp.direction[1] == 0.0 && fp.direction[2] == 0.0);

  fiberfoam_cloud *cloud = (fiberfoam_cloud *)&cp; /* a sentinel: must stay untouched */
  STATUS(fiberfoam_cloud_new(NULL, &cloud), FIBERFOAM_NULL_POINTER);
  MESSAGE(NULL, "'params'");
  STATUS(fiberfoam_cloud_new(&cp, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(NULL, "cloud_out");
  cp.inertia = 2;
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(NULL, "inertia");
  cp.inertia = 1;
  cp.inertial_drag = 7;
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(NULL, "inertial_drag");
  cp.inertial_drag = FIBERFOAM_INERTIAL_DRAG_OFF;
  cp.hydrodynamics = 5;
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(NULL, "hydrodynamics");
  cp.hydrodynamics = FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY;
  cp.time_integration = 2;
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(NULL, "time_integration");
  cp.time_integration = FIBERFOAM_TIME_INTEGRATION_EULER;
  cp.viscosity = -1.0;
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(NULL, "viscosity");
  CHECK(cloud == (fiberfoam_cloud *)&cp);
}

static void test_null_handle(void) {
  fiberfoam_fiber_params fp = fibre(1, 0, 0, 0, 0, 0);
  size_t n = 0;
  int32_t active = 0;
  double t = 0.0;
  char buf[8];
  fiberfoam_segment_state st;
  fiberfoam_fiber_diagnostics d;
  fiberfoam_time_step_limits l;
  fiberfoam_step_report r;
  double v[3] = {0, 0, 0};
  STATUS(fiberfoam_cloud_add_fiber(NULL, &fp, &n), FIBERFOAM_NULL_POINTER);
  MESSAGE(NULL, "argument 'cloud' is NULL");
  STATUS(fiberfoam_cloud_fiber_count(NULL, &n), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_segment_count(NULL, &n), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_fiber_active(NULL, 0, &active), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_deactivate_fiber(NULL, 0), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_time(NULL, &t), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_set_time(NULL, 1.0), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_segment_centres(NULL, v, 3), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_step(NULL, 1e-3, v, 3, v, 3, &r), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_segment_states(NULL, &st, 1), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_restore_fiber(NULL, 0, &st, 1), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_fiber_diagnostics(NULL, 0, &d), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_time_step_limits(NULL, 0, &l), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_write_vtk(NULL, "/tmp", "f", 0.0), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_last_error(NULL, buf, sizeof buf, &n), FIBERFOAM_NULL_POINTER);
  MESSAGE(NULL, "argument 'cloud' is NULL");
  STATUS(fiberfoam_last_error(NULL, 8, &n), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_last_error(buf, sizeof buf, NULL), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_last_error(buf, 0, &n), FIBERFOAM_BUFFER_LENGTH);
  fiberfoam_cloud_free(NULL); /* accepted */
  ++passed;
}

static void test_too_many_substeps(void) {
  fiberfoam_cloud_params cp;
  fiberfoam_cloud *cloud = NULL;
  STATUS(fiberfoam_cloud_params_default(&cp), FIBERFOAM_OK);
  cp.inertia = 0;
  cp.max_substeps = 3;
  /* The explicit scheme, whose bending limit needs sub-steps. */
  cp.bending = FIBERFOAM_BENDING_EXPLICIT;
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_OK);
  if (!cloud) return;
  fiberfoam_fiber_params fp = fibre(1, 1, 0, 0, 0, 0);
  fp.youngs_modulus = 2e9;
  size_t f = 99;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &fp, &f), FIBERFOAM_OK);
  fiberfoam_time_step_limits lim;
  STATUS(fiberfoam_cloud_time_step_limits(cloud, f, &lim), FIBERFOAM_OK);
  double c[12], v[12], g[36];
  CHECK(sample_shear(cloud, 10.0, 4, c, v, g));
  fiberfoam_step_report r = {-1.0, 0u, 0u};
  STATUS(fiberfoam_cloud_step(cloud, 100.0 * lim.binding, v, 12, g, 36, &r),
         FIBERFOAM_TOO_MANY_SUBSTEPS);
  MESSAGE(cloud, "max_substeps = 3");
  CHECK(r.time == -1.0 && r.max_substeps == 0u);
  double t = -1.0;
  STATUS(fiberfoam_cloud_time(cloud, &t), FIBERFOAM_OK);
  CHECK(t == 0.0);
  fiberfoam_cloud_free(cloud);
}

/* Contacts: two fibres along z in the shear, their axes d/2 apart in y, pass each other. With
 * frictionless hard contact they leave one diameter apart (docs/contacts.md); bad parameters,
 * a bad box, NULL and a wrong census length are refused and nothing is written. */
static double crossing_offset(int contacts_on, double *least_gap) {
  fiberfoam_cloud_params cp;
  fiberfoam_cloud *cloud = NULL;
  STATUS(fiberfoam_cloud_params_default(&cp), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_OK);
  if (!cloud) return NAN;
  const double d = 5e-5, h = 0.5 * d;
  fiberfoam_fiber_params upper = fibre(0, 0, 1, -3 * d, 0.5 * h, 0);
  fiberfoam_fiber_params lower = fibre(0, 0, 1, 3 * d, -0.5 * h, 0);
  size_t a = 9, b = 9;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &upper, &a), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_add_fiber(cloud, &lower, &b), FIBERFOAM_OK);
  if (contacts_on) {
    fiberfoam_contact_params p;
    STATUS(fiberfoam_contact_params_default(&p), FIBERFOAM_OK);
    p.model = FIBERFOAM_CONTACTS_CONSTRAINT;
    p.tolerance = 1e-5;
    STATUS(fiberfoam_cloud_set_contacts(cloud, &p), FIBERFOAM_OK);
    STATUS(fiberfoam_cloud_set_contact_box(cloud, NULL, 0.0), FIBERFOAM_OK);
  }
  double c[24], v[24], g[72];
  *least_gap = INFINITY;
  for (int step = 0; step < 1000; ++step) {
    CHECK(sample_shear(cloud, 10.0, 8, c, v, g));
    fiberfoam_step_report r;
    fiberfoam_status st = fiberfoam_cloud_step(cloud, 2e-3, v, 24, g, 72, &r);
    if (st != FIBERFOAM_OK) {
      STATUS(st, FIBERFOAM_OK);
      break;
    }
    fiberfoam_fiber_contacts per[2];
    fiberfoam_contact_totals totals;
    STATUS(fiberfoam_cloud_contact_census(cloud, per, 2, &totals), FIBERFOAM_OK);
    if (totals.min_gap < *least_gap) *least_gap = totals.min_gap;
  }
  fiberfoam_segment_state s[8];
  STATUS(fiberfoam_cloud_segment_states(cloud, s, 8), FIBERFOAM_OK);
  fiberfoam_cloud_free(cloud);
  CHECK(s[0].position[0] > s[4].position[0] + 2 * d);
  return (s[0].position[1] - s[4].position[1]) / d;
}

static void test_contacts(void) {
  fiberfoam_contact_params p;
  STATUS(fiberfoam_contact_params_default(NULL), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_contact_params_default(&p), FIBERFOAM_OK);
  CHECK(p.model == FIBERFOAM_CONTACTS_NONE && p.tolerance == 1e-4 && p.max_passes == 2000u);

  fiberfoam_cloud_params cp;
  fiberfoam_cloud *cloud = NULL;
  STATUS(fiberfoam_cloud_params_default(&cp), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_OK);
  if (!cloud) return;
  fiberfoam_fiber_params fp = fibre(0, 0, 1, 0, 0, 0);
  size_t f = 9;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &fp, &f), FIBERFOAM_OK);
  fiberfoam_contact_params bad = p;
  bad.model = 7;
  STATUS(fiberfoam_cloud_set_contacts(cloud, &bad), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "contact_params.model");
  bad = p;
  bad.model = FIBERFOAM_CONTACTS_CONSTRAINT;
  bad.static_friction = 0.2;
  bad.kinetic_friction = 0.3;
  STATUS(fiberfoam_cloud_set_contacts(cloud, &bad), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "kinetic_friction");
  STATUS(fiberfoam_cloud_set_contacts(cloud, NULL), FIBERFOAM_NULL_POINTER);
  const double bad_box[3] = {1e-3, -1.0, 1e-3};
  STATUS(fiberfoam_cloud_set_contact_box(cloud, bad_box, 0.0), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "box.size");
  fiberfoam_fiber_contacts per[2] = {{7u, 7.0}, {7u, 7.0}};
  fiberfoam_contact_totals totals;
  totals.passes = 99u;
  STATUS(fiberfoam_cloud_contact_census(cloud, per, 2, &totals), FIBERFOAM_BUFFER_LENGTH);
  CHECK(totals.passes == 99u && per[0].contacts == 7u);
  STATUS(fiberfoam_cloud_contact_census(cloud, NULL, 0, NULL), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_contact_census(cloud, per, 1, &totals), FIBERFOAM_OK);
  CHECK(per[0].contacts == 0u && isinf(per[0].min_gap) && totals.touching == 0u);
  double limit = -1.0;
  STATUS(fiberfoam_cloud_contact_step_limit(cloud, &limit), FIBERFOAM_OK);
  CHECK(limit == 0.0);
  STATUS(fiberfoam_cloud_contact_step_limit(cloud, NULL), FIBERFOAM_NULL_POINTER);
  fiberfoam_cloud_free(cloud);

  double least = 0;
  const double with = crossing_offset(1, &least);
  printf("contacts: crossing fibres leave %.5f d apart, smallest gap %.3e m\n", with, least);
  CHECK(fabs(with - 1.0) < 0.01);
  CHECK(least > -1e-3 * 5e-5);
  const double without = crossing_offset(0, &least);
  CHECK(fabs(without - 0.5) < 1e-3);
}

int main(int argc, char **argv) {
  const char *scratch = argc > 1 ? argv[1] : "/tmp/fiberfoam-fake-solver";
  test_version_and_descriptions();
  test_parameters();
  test_null_handle();
  test_too_many_substeps();
  test_contacts();

  fiberfoam_cloud_params cp;
  fiberfoam_cloud *cloud = NULL;
  STATUS(fiberfoam_cloud_params_default(&cp), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_new(&cp, &cloud), FIBERFOAM_OK);
  if (!cloud) {
    printf("%d passed, %d failed\n", passed, failed + 1);
    return 1;
  }
  char buf[16];
  size_t n = 7;
  STATUS(fiberfoam_cloud_last_error(cloud, buf, sizeof buf, &n), FIBERFOAM_OK);
  CHECK(n == 0 && buf[0] == '\0');

  /* Fibre 0: four segments in the shear plane at 45 degrees. Fibre 1: one segment, also at 45
     degrees, at y = 1 mm; a single segment turns through the velocity gradient alone, so its
     sense of rotation checks the gradient convention. */
  const double s2 = sqrt(0.5);
  fiberfoam_fiber_params f0p = fibre(s2, s2, 0, 0, 0, 0);
  fiberfoam_fiber_params f1p = fibre(s2, s2, 0, 0, 1e-3, 0);
  f1p.segments = 1;
  size_t f0 = 99, f1 = 99;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &f0p, &f0), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_add_fiber(cloud, &f1p, &f1), FIBERFOAM_OK);
  CHECK(f0 == 0 && f1 == 1);
  size_t idx = 42;
  STATUS(fiberfoam_cloud_add_fiber(cloud, NULL, &idx), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "'params'");
  STATUS(fiberfoam_cloud_add_fiber(cloud, &f0p, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "fiber_out");
  fiberfoam_fiber_params bad = f0p;
  bad.constraint = 9;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &bad, &idx), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "fiber.constraint");
  bad = f0p;
  bad.has_shear_modulus = 2;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &bad, &idx), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "fiber.has_shear_modulus");
  bad = f0p;
  bad.has_initial_shape = 1;
  bad.initial_curvature_radius = -2.0;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &bad, &idx), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "fiber.initial_curvature_radius");
  bad = f0p;
  bad.diameter = -1.0;
  STATUS(fiberfoam_cloud_add_fiber(cloud, &bad, &idx), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "fiber.diameter");
  CHECK(idx == 42);

  size_t fibres = 0, segs = 0;
  STATUS(fiberfoam_cloud_fiber_count(cloud, &fibres), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_segment_count(cloud, &segs), FIBERFOAM_OK);
  CHECK(fibres == 2 && segs == 5);
  STATUS(fiberfoam_cloud_fiber_count(cloud, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "count_out");
  STATUS(fiberfoam_cloud_segment_count(cloud, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "count_out");

  double centres[24], velocity[24], grad_u[72];
  STATUS(fiberfoam_cloud_segment_centres(cloud, centres, 14), FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "buffer 'centres' has length 14, expected 15");
  STATUS(fiberfoam_cloud_segment_centres(cloud, NULL, 15), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "centres");

  fiberfoam_fiber_diagnostics d0;
  STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f0, &d0), FIBERFOAM_OK);
  const double angle0 = atan2(d0.end_to_end[1], d0.end_to_end[0]);
  CHECK(fabs(angle0 - M_PI / 4) < 1e-12);
  /* Segments of l/d = 0.25 mm / 50 um = 5: inside the range of Cox's fit. */
  CHECK(d0.extrapolated_drag_segments == 0);
  CHECK(fabs(d0.min_segment_aspect_ratio - 5.0) < 1e-12);
  CHECK(FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO == 3.0);
  STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f1, &d0), FIBERFOAM_OK);
  CHECK(fabs(atan2(d0.end_to_end[1], d0.end_to_end[0]) - M_PI / 4) < 1e-12);

  /* The stresslets recorded from here on (off by default; recording changes no result). */
  STATUS(fiberfoam_cloud_record_stresslets(cloud, 1), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_record_stresslets(NULL, 1), FIBERFOAM_NULL_POINTER);

  /* 50 steps of 1 ms in simple shear at 10 1/s. */
  const double rate = 10.0, dt = 1e-3;
  const int steps = 50;
  fiberfoam_step_report report;
  int steps_ok = 1;
  for (int k = 0; k < steps; ++k) {
    if (!sample_shear(cloud, rate, 5, centres, velocity, grad_u)) steps_ok = 0;
    fiberfoam_status st = fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 45, &report);
    if (st != FIBERFOAM_OK) {
      printf("step %d: %s: %s\n", k, status_name(st), last_error(cloud));
      steps_ok = 0;
      break;
    }
    if (fabs(report.time - (k + 1) * dt) > 1e-12 || report.max_substeps < 1u ||
        report.total_substeps < 2u)
      steps_ok = 0;
  }
  CHECK(steps_ok);
  double time = 0.0;
  STATUS(fiberfoam_cloud_time(cloud, &time), FIBERFOAM_OK);
  CHECK(fabs(time - steps * dt) < 1e-12);
  STATUS(fiberfoam_cloud_time(cloud, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "time_out");

  /* Both fibres turn clockwise seen from +z, towards the flow direction, as Jeffery's orbit
     says: d(phi)/dt = -rate (r^2 sin^2 phi + cos^2 phi)/(r^2 + 1), i.e.
     atan(r tan phi) = atan(r tan phi0) - rate t r/(r^2 + 1), with r Cox's equivalent aspect
     ratio 1.24 a/sqrt(ln a) of the fibre's a = l/d = 20. A single segment turns through the
     velocity gradient alone: passed without the transpose, the gradient would turn it the
     other way. */
  fiberfoam_fiber_diagnostics d1;
  STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f1, &d1), FIBERFOAM_OK);
  const double turn1 = atan2(d1.end_to_end[1], d1.end_to_end[0]) - angle0;
  STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f0, &d1), FIBERFOAM_OK);
  const double turn = atan2(d1.end_to_end[1], d1.end_to_end[0]) - angle0;
  const double r_e = 1.24 * 20.0 / sqrt(log(20.0));
  const double jeffery = atan(tan(atan(r_e * tan(angle0)) - rate * time * r_e / (r_e * r_e + 1)) /
                              r_e) - angle0;
  printf("in %.3f s of shear at %.1f 1/s fibre 0 (4 segments) turned by %.5f rad, fibre 1 "
         "(1 segment) by %.5f rad; Jeffery (r = %.2f): %.5f rad\n",
         time, rate, turn, turn1, r_e, jeffery);
  CHECK(jeffery < -0.19);
  CHECK(fabs(turn1 - jeffery) < 0.01 * fabs(jeffery));
  CHECK(fabs(turn - jeffery) < 0.02 * fabs(jeffery));
  CHECK(d1.length_error < 1e-9);
  CHECK(all_finite(d1.end_to_end, 3) && isfinite(d1.max_bend_angle));
  STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f0, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "diagnostics_out");
  STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, 5, &d1), FIBERFOAM_FIBER_INDEX);
  MESSAGE(cloud, "fibre index 5");

  /* Fibre 1 (one segment, centre at y = 1 mm) is carried along x at rate * y. */
  fiberfoam_segment_state states[5];
  STATUS(fiberfoam_cloud_segment_states(cloud, states, 5), FIBERFOAM_OK);
  int finite = 1;
  for (int s = 0; s < 5; ++s) {
    finite &= all_finite(states[s].position, 3) & all_finite(states[s].frame, 9) &
              all_finite(states[s].velocity, 3) & all_finite(states[s].angular_velocity, 3);
    CHECK(states[s].fiber == (size_t)(s / 4) && states[s].segment == (size_t)(s % 4));
  }
  CHECK(finite);
  const double x1 = states[4].position[0];
  printf("fibre 1 carried to x = %.6e m (rate y t = %.6e m)\n", x1, rate * 1e-3 * time);
  CHECK(fabs(x1 - rate * 1e-3 * time) < 0.01 * rate * 1e-3 * time);
  CHECK(fabs(states[4].position[1] - 1e-3) < 1e-6);
  CHECK(states[0].bend_angle == 0.0 && states[0].twist_angle == 0.0);
  CHECK(states[4].bend_angle == 0.0 && states[4].twist_angle == 0.0);
  CHECK(states[1].bend_angle >= 0.0 && states[1].bend_angle < 0.1);
  CHECK(fabs(states[0].length - 2.5e-4) < 1e-15 && states[0].diameter == 5e-5);
  CHECK(fabs(states[4].length - 1e-3) < 1e-15);
  /* Frames are row-major with the axes as columns: column 2 (entries 2, 5, 8) of the single
     segment is its axis, along its end-to-end vector; columns are orthonormal. */
  {
    const double *fr = states[4].frame;
    const double e = sqrt(d1.end_to_end[0] * d1.end_to_end[0] +
                          d1.end_to_end[1] * d1.end_to_end[1] +
                          d1.end_to_end[2] * d1.end_to_end[2]);
    fiberfoam_fiber_diagnostics d2;
    STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f1, &d2), FIBERFOAM_OK);
    const double cosine =
        (fr[2] * d2.end_to_end[0] + fr[5] * d2.end_to_end[1] + fr[8] * d2.end_to_end[2]) /
        1e-3;
    CHECK(fabs(cosine - 1.0) < 1e-12);
    CHECK(fabs(fr[0] * fr[2] + fr[3] * fr[5] + fr[6] * fr[8]) < 1e-12);
    CHECK(fabs(fr[0] * fr[0] + fr[3] * fr[3] + fr[6] * fr[6] - 1.0) < 1e-12);
    CHECK(fabs(e - 1e-3) < 1e-6); /* fibre 0's chord: a slightly flexed 1 mm fibre */
  }
  /* The stresslet: fibre 0's is the sum of its segments' shares; fibre 1, one rigid segment
     turning with the flow, has zeta_par L^3/12 (p.E p) p p (the core's tests/stresslet.rs),
     zeta_par = 2 pi eta / (ln 2r - 0.807), r = L/d = 20, p.E p = rate p_x p_y: its xy
     component within 1 % (the direction of the last sub-step's start against the current
     one). Positive: a fibre stretched in shear adds viscosity. */
  {
    fiberfoam_fiber_diagnostics df0, df1;
    STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f0, &df0), FIBERFOAM_OK);
    STATUS(fiberfoam_cloud_fiber_diagnostics(cloud, f1, &df1), FIBERFOAM_OK);
    int sums = 1;
    for (int k = 0; k < 6; ++k) {
      double sum = 0.0;
      for (int s = 0; s < 4; ++s) sum += states[s].stresslet[k];
      sums &= fabs(sum - df0.stresslet[k]) <= 1e-12 * fabs(df0.stresslet[1]);
    }
    CHECK(sums);
    CHECK(df0.stresslet[1] > 0.0 && df1.stresslet[1] > 0.0);
    const double px = df1.end_to_end[0] / 1e-3, py = df1.end_to_end[1] / 1e-3;
    const double zeta_par = 2.0 * M_PI * cp.viscosity / (log(2.0 * 20.0) - 0.807);
    const double want = zeta_par * 1e-9 / 12.0 * rate * px * py * px * py;
    printf("fibre 1 stresslet S_xy = %.6e N m, zeta_par L^3/12 (p.E p) p_x p_y = %.6e N m\n",
           df1.stresslet[1], want);
    CHECK(fabs(df1.stresslet[1] - want) < 0.01 * want);
    CHECK(memcmp(states[4].stresslet, df1.stresslet, sizeof df1.stresslet) == 0);
  }
  fiberfoam_segment_state sentinel[6];
  memset(sentinel, 0xab, sizeof sentinel);
  fiberfoam_segment_state copy[6];
  memcpy(copy, sentinel, sizeof copy);
  STATUS(fiberfoam_cloud_segment_states(cloud, copy, 6), FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "buffer 'states' has length 6, expected 5");
  CHECK(memcmp(copy, sentinel, sizeof copy) == 0);
  STATUS(fiberfoam_cloud_segment_states(cloud, NULL, 5), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "states");

  /* Failed steps: the cloud and the report stay as they were. */
  CHECK(sample_shear(cloud, rate, 5, centres, velocity, grad_u));
  fiberfoam_step_report untouched = {-3.0, 3u, 3u};
  report = untouched;
  velocity[3 * 4 + 1] = NAN;
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 45, &report),
         FIBERFOAM_NON_FINITE);
  MESSAGE(cloud, "'velocity'");
  MESSAGE(cloud, "active segment 4");
  velocity[3 * 4 + 1] = 0.0;
  grad_u[9 * 2 + 8] = INFINITY;
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 45, &report),
         FIBERFOAM_NON_FINITE);
  MESSAGE(cloud, "'grad_u'");
  MESSAGE(cloud, "active segment 2");
  grad_u[9 * 2 + 8] = 0.0;
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 12, grad_u, 45, &report),
         FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "buffer 'velocity' has length 12, expected 15");
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 36, &report),
         FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "buffer 'grad_u' has length 36, expected 45");
  STATUS(fiberfoam_cloud_step(cloud, dt, NULL, 15, grad_u, 45, &report), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "velocity");
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, NULL, 45, &report),
         FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "grad_u");
  STATUS(fiberfoam_cloud_step(cloud, -dt, velocity, 15, grad_u, 45, &report),
         FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "'dt'");
  CHECK(report.time == untouched.time && report.max_substeps == untouched.max_substeps &&
        report.total_substeps == untouched.total_substeps);
  fiberfoam_segment_state after[5];
  STATUS(fiberfoam_cloud_segment_states(cloud, after, 5), FIBERFOAM_OK);
  CHECK(memcmp(after, states, sizeof after) == 0);
  /* report_out may be NULL */
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 45, NULL), FIBERFOAM_OK);

  /* Restart: the states read back restore to themselves. */
  STATUS(fiberfoam_cloud_segment_states(cloud, states, 5), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f0, states, 4), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_segment_states(cloud, after, 5), FIBERFOAM_OK);
  {
    double worst = 0.0;
    for (int s = 0; s < 4; ++s) {
      for (int k = 0; k < 3; ++k) {
        worst = fmax(worst, fabs(after[s].position[k] - states[s].position[k]) / 1e-3);
        worst = fmax(worst, fabs(after[s].velocity[k] - states[s].velocity[k]));
      }
      for (int k = 0; k < 9; ++k) worst = fmax(worst, fabs(after[s].frame[k] - states[s].frame[k]));
    }
    CHECK(worst < 1e-12);
  }
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f0, states, 3), FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "buffer 'states' has length 3, expected 4");
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f0, NULL, 4), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "states");
  STATUS(fiberfoam_cloud_restore_fiber(cloud, 7, states, 4), FIBERFOAM_FIBER_INDEX);
  MESSAGE(cloud, "fibre index 7");
  /* states[4] belongs to fibre 1: restoring fibre 1 from it works, as fibre 0 it does not. */
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f1, states + 4, 1), FIBERFOAM_OK);
  fiberfoam_segment_state wrong[4];
  memcpy(wrong, states, sizeof wrong);
  wrong[0].fiber = 1;
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f0, wrong, 4), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "states[0].fiber");
  memcpy(wrong, states, sizeof wrong);
  wrong[2].segment = 3;
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f0, wrong, 4), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "states[2].segment");
  memcpy(wrong, states, sizeof wrong);
  wrong[3].frame[4] = NAN;
  STATUS(fiberfoam_cloud_restore_fiber(cloud, f0, wrong, 4), FIBERFOAM_NON_FINITE);
  MESSAGE(cloud, "states[3].frame");

  fiberfoam_time_step_limits lim;
  STATUS(fiberfoam_cloud_time_step_limits(cloud, f0, &lim), FIBERFOAM_OK);
  CHECK(lim.binding == fmin(lim.bending, lim.twisting) && lim.binding > 0.0);
  /* Implicit bending (the default): no bending limit, the explicit one reported beside it. */
  CHECK(isinf(lim.bending) && lim.explicit_bending > 0.0 && isfinite(lim.explicit_bending));
  CHECK(lim.inertial_relaxation > 0.0);
  STATUS(fiberfoam_cloud_time_step_limits(cloud, f0, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "limits_out");
  STATUS(fiberfoam_cloud_time_step_limits(cloud, 2, &lim), FIBERFOAM_FIBER_INDEX);
  MESSAGE(cloud, "fibre index 2");

  STATUS(fiberfoam_cloud_set_time(cloud, 1.5), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_time(cloud, &time), FIBERFOAM_OK);
  CHECK(time == 1.5);
  STATUS(fiberfoam_cloud_set_time(cloud, NAN), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "'time'");

  /* VTK output. */
  mkdir(scratch, 0755);
  char dir[900];
  snprintf(dir, sizeof dir, "%s/vtk", scratch);
  STATUS(fiberfoam_cloud_write_vtk(cloud, dir, "fibers", 1.5), FIBERFOAM_OK);
  {
    char path[1000];
    snprintf(path, sizeof path, "%s/fibers_0.vtp", dir);
    FILE *f = fopen(path, "r");
    CHECK(f != NULL);
    if (f) fclose(f);
    snprintf(path, sizeof path, "%s/fibers.vtp.series", dir);
    f = fopen(path, "r");
    CHECK(f != NULL);
    if (f) fclose(f);
  }
  STATUS(fiberfoam_cloud_write_vtk(cloud, NULL, "fibers", 1.5), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "directory");
  STATUS(fiberfoam_cloud_write_vtk(cloud, dir, NULL, 1.5), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "name");
  STATUS(fiberfoam_cloud_write_vtk(cloud, dir, "bad\xff", 1.5), FIBERFOAM_INVALID_UTF8);
  MESSAGE(cloud, "'name' is not valid UTF-8");
  STATUS(fiberfoam_cloud_write_vtk(cloud, dir, "a/b", 1.5), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "'name'");
  STATUS(fiberfoam_cloud_write_vtk(cloud, "/proc/fiberfoam-no-such-dir", "f", 1.5), FIBERFOAM_IO);
  MESSAGE(cloud, "/proc/fiberfoam-no-such-dir");

  /* Deactivation. */
  int32_t active = -1;
  STATUS(fiberfoam_cloud_fiber_active(cloud, f1, &active), FIBERFOAM_OK);
  CHECK(active == 1);
  STATUS(fiberfoam_cloud_deactivate_fiber(cloud, f0), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_fiber_active(cloud, f0, &active), FIBERFOAM_OK);
  CHECK(active == 0);
  STATUS(fiberfoam_cloud_segment_count(cloud, &segs), FIBERFOAM_OK);
  CHECK(segs == 1);
  STATUS(fiberfoam_cloud_fiber_count(cloud, &fibres), FIBERFOAM_OK);
  CHECK(fibres == 2);
  STATUS(fiberfoam_cloud_deactivate_fiber(cloud, 2), FIBERFOAM_FIBER_INDEX);
  MESSAGE(cloud, "fibre index 2");
  STATUS(fiberfoam_cloud_fiber_active(cloud, 2, &active), FIBERFOAM_FIBER_INDEX);
  STATUS(fiberfoam_cloud_fiber_active(cloud, f0, NULL), FIBERFOAM_NULL_POINTER);
  MESSAGE(cloud, "active_out");
  CHECK(sample_shear(cloud, rate, 1, centres, velocity, grad_u));
  STATUS(fiberfoam_cloud_segment_states(cloud, states, 1), FIBERFOAM_OK);
  CHECK(states[0].fiber == f1);
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 3, grad_u, 9, &report), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 45, &report),
         FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "expected 3");

  /* Replacing an inactive fibre: active again under its index; an active one is refused. */
  STATUS(fiberfoam_cloud_replace_fiber(cloud, f1, &f0p), FIBERFOAM_INVALID_PARAMETER);
  MESSAGE(cloud, "inactive fibre");
  STATUS(fiberfoam_cloud_replace_fiber(cloud, f0, NULL), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_replace_fiber(cloud, 2, &f0p), FIBERFOAM_FIBER_INDEX);
  STATUS(fiberfoam_cloud_replace_fiber(NULL, f0, &f0p), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_replace_fiber(cloud, f0, &f0p), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_fiber_active(cloud, f0, &active), FIBERFOAM_OK);
  CHECK(active == 1);
  STATUS(fiberfoam_cloud_fiber_count(cloud, &fibres), FIBERFOAM_OK);
  CHECK(fibres == 2);
  STATUS(fiberfoam_cloud_segment_count(cloud, &segs), FIBERFOAM_OK);
  CHECK(segs == f0p.segments + 1); /* f0 again, beside f1's one segment */
  STATUS(fiberfoam_cloud_deactivate_fiber(cloud, f0), FIBERFOAM_OK);
  STATUS(fiberfoam_cloud_step(cloud, dt, velocity, 15, grad_u, 45, &report),
         FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "expected 3");

  /* The last-error function itself: truncation, NULLs, zero length. */
  STATUS(fiberfoam_cloud_last_error(cloud, buf, 5, &n), FIBERFOAM_OK);
  CHECK(n == 4 && strcmp(buf, "buff") == 0);
  STATUS(fiberfoam_cloud_last_error(cloud, NULL, 5, &n), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_last_error(cloud, buf, 5, NULL), FIBERFOAM_NULL_POINTER);
  STATUS(fiberfoam_cloud_last_error(cloud, buf, 0, &n), FIBERFOAM_BUFFER_LENGTH);
  MESSAGE(cloud, "expected 3"); /* unchanged by the failures above */

  fiberfoam_cloud_free(cloud);

  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
