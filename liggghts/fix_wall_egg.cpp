// fix wall/egg: walls for eggs, with pair_style egg's force law: lines
// (egg_wall_query) and finite two-sided segments (egg_segment_query), fixed,
// moving at a set velocity or servo-controlled to a stress, in the manner of
// LIGGGHTS' fix wall/gran and its servo walls.  A wall is a rigid body of
// infinite mass: the effective mass of a contact is the egg's.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "atom.h"
#include "comm.h"
#include "egg_styles.hpp"
#include "error.h"
#include "input.h"
#include "lammps.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "variable.h"

#include <mpi.h>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::FixConst;

namespace egg_host {

void InputValue::parse(Error *error, const std::string &what, const char *text, NumberRange range)
{
    if (std::strncmp(text, "v_", 2) == 0 && text[2] != '\0') {
        variable = text + 2;
        return;
    }
    variable.clear();
    number = parse_number(error, what, text, range);
}

void InputValue::init(LAMMPS *lmp, const std::string &what)
{
    if (variable.empty()) return;
    index = lmp->input->variable->find(const_cast<char *>(variable.c_str()));
    if (index < 0 || !lmp->input->variable->equalstyle(index)) {
        const std::string msg = what + ": v_" + variable + " is not an equal-style variable";
        lmp->error->all(FLERR, msg.c_str());
    }
}

double InputValue::value(LAMMPS *lmp) const
{
    if (variable.empty()) return number;
    lmp->modify->clearstep_compute();
    const double v = lmp->input->variable->compute_equal(index);
    lmp->modify->addstep_compute(lmp->update->ntimestep + 1);
    return v;
}

namespace {

const char *kUsage = "(xplane LO HI, yplane LO HI, line PX PY NX NY, segment X0 Y0 X1 Y1; "
                     "vel VX VY; servo target_val S vel_max V kp KP ki KI kd KD; length L; mu MU)";

}  // namespace

// fix ID group wall/egg WALL [WALL ...] [vel VX VY] [servo target_val S vel_max V kp KP ki KI kd KD]
//                      [length L] [mu MU]
//   WALL: xplane LO HI | yplane LO HI (NULL: no wall on that side) | line PX PY NX NY | segment X0 Y0 X1 Y1
FixWallEgg::FixWallEgg(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
{
    const std::string style = "fix wall/egg";
    auto need = [&](int iarg, int n, const char *what) {
        if (iarg + n >= narg) {
            const std::string msg = style + ": " + what;
            error->all(FLERR, msg.c_str());
        }
    };
    auto add = [&](Kind kind, const double p[2], const double q[2], const std::string &name) {
        if (nwalls_ == kMaxWalls) error->all(FLERR, "fix wall/egg: at most eight walls in one fix");
        Wall &w = walls_[nwalls_++];
        w.kind = kind;
        w.p[0] = p[0];
        w.p[1] = p[1];
        w.q[0] = q[0];
        w.q[1] = q[1];
        w.name = name;
    };
    for (int iarg = 3; iarg < narg;) {
        const std::string key = arg[iarg];
        if (key == "xplane" || key == "yplane") {
            need(iarg, 2, "xplane and yplane take two positions, LO and HI (or NULL)");
            const int axis = key == "xplane" ? 0 : 1;
            for (int side = 0; side < 2; side++) {
                const char *text = arg[iarg + 1 + side];
                if (std::strcmp(text, "NULL") == 0) continue;
                const std::string name = key + (side == 0 ? " LO" : " HI");
                const double at = parse_number(error, style + ": " + name, text, NumberRange::kFinite);
                const double p[2] = {axis == 0 ? at : 0.0, axis == 1 ? at : 0.0};
                const double n[2] = {axis == 0 ? (side == 0 ? 1.0 : -1.0) : 0.0,
                                     axis == 1 ? (side == 0 ? 1.0 : -1.0) : 0.0};
                add(Kind::kLine, p, n, name + " = " + text);
            }
            iarg += 3;
        } else if (key == "line" || key == "segment") {
            need(iarg, 4, key == "line" ? "line takes a point and a normal, PX PY NX NY"
                                        : "segment takes its two ends, X0 Y0 X1 Y1");
            double v[4];
            const char *names[4] = {"1", "2", "3", "4"};
            for (int k = 0; k < 4; k++)
                v[k] = parse_number(error, style + ": " + key + " number " + names[k], arg[iarg + 1 + k],
                                    NumberRange::kFinite);
            if (key == "line" && v[2] == 0.0 && v[3] == 0.0) error->all(FLERR, "fix wall/egg: a line's normal NX NY must not be zero");
            if (key == "segment" && v[0] == v[2] && v[1] == v[3])
                error->all(FLERR, "fix wall/egg: a segment's two ends must differ");
            if (key == "line") {
                const double len = std::hypot(v[2], v[3]);
                v[2] /= len;
                v[3] /= len;
            }
            char name[256];
            std::snprintf(name, sizeof name, "%s %g %g %g %g", key.c_str(), v[0], v[1], v[2], v[3]);
            add(key == "line" ? Kind::kLine : Kind::kSegment, v, v + 2, name);
            iarg += 5;
        } else if (key == "vel") {
            need(iarg, 2, "vel takes two velocities, VX VY (numbers or v_NAME)");
            vel_[0].parse(error, style + ": vel VX", arg[iarg + 1], NumberRange::kFinite);
            vel_[1].parse(error, style + ": vel VY", arg[iarg + 2], NumberRange::kFinite);
            moving_ = true;
            iarg += 3;
        } else if (key == "servo") {
            iarg++;
            parse_servo(narg, arg, &iarg);
        } else if (key == "mu") {
            need(iarg, 1, "mu takes the walls' friction coefficient");
            mu_ = parse_number(error, style + ": mu", arg[iarg + 1], NumberRange::kNonNegative);
            has_mu_ = true;
            iarg += 2;
        } else if (key == "length") {
            need(iarg, 1, "length takes the wall's length for its stress (a number or v_NAME)");
            length_.parse(error, style + ": length", arg[iarg + 1], NumberRange::kPositive);
            has_length_ = true;
            iarg += 2;
        } else {
            const std::string msg = style + ": unknown keyword '" + key + "' " + kUsage;
            error->all(FLERR, msg.c_str());
        }
    }
    if (nwalls_ == 0) {
        const std::string msg = style + ": no wall given " + kUsage;
        error->all(FLERR, msg.c_str());
    }
    if (servo_.on && nwalls_ != 1)
        error->all(FLERR, "fix wall/egg: servo controls one wall: give one line, segment or plane side in this fix");
    if (servo_.on && moving_) error->all(FLERR, "fix wall/egg: give vel or servo, not both");
    if (servo_.on && walls_[0].kind == Kind::kLine && !has_length_)
        error->all(FLERR, "fix wall/egg: a servo line needs its length for the stress: length L (or v_NAME)");
    // f_ID: the energy of the walls' springs; f_ID[1..7]: the force on the
    // walls (x, y), its normal part and per unit length, the position and
    // the normal velocity of the first wall
    scalar_flag = 1;
    vector_flag = 1;
    size_vector = 7;
    global_freq = 1;
    extscalar = 1;
    extvector = 0;
    create_attribute = 1;
    restart_global = 1;
    restart_peratom = 1;
    grow_arrays(atom->nmax);
    atom->add_callback(0);
    atom->add_callback(1);
    for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

void FixWallEgg::parse_servo(int narg, char **arg, int *iarg)
{
    const std::string style = "fix wall/egg: servo ";
    bool have[5] = {false, false, false, false, false};
    const char *names[5] = {"target_val", "vel_max", "kp", "ki", "kd"};
    double *values[5] = {nullptr, &servo_.vel_max, &servo_.kp, &servo_.ki, &servo_.kd};
    while (*iarg + 1 < narg) {
        int k = 0;
        while (k < 5 && std::strcmp(arg[*iarg], names[k]) != 0) k++;
        if (k == 5) break;
        if (k == 0) servo_.target.parse(error, style + names[k], arg[*iarg + 1], NumberRange::kPositive);
        else
            *values[k] = parse_number(error, style + names[k], arg[*iarg + 1],
                                      k == 1 ? NumberRange::kPositive : NumberRange::kNonNegative);
        have[k] = true;
        *iarg += 2;
    }
    for (int k = 0; k < 2; k++)
        if (!have[k]) {
            const std::string msg = style + "needs " + names[k] + " (target_val S vel_max V kp KP ki KI kd KD)";
            error->all(FLERR, msg.c_str());
        }
    if (!have[2]) servo_.kp = 1.0;  // (LIGGGHTS' servo walls need a gain too; 1: full speed at 100% error)
    servo_.on = true;
}

// fix_modify ID vel VX VY | servo on|off | target_val S: the next stage of an
// experiment with the same walls (their springs and servo state kept):
// `vel` moves the wall at a set velocity (the servo paused), `servo on`
// resumes the servo, `servo off` stops the wall, `target_val` sets a new target.
int FixWallEgg::modify_param(int narg, char **arg)
{
    const std::string style = "fix_modify (fix wall/egg): ";
    if (std::strcmp(arg[0], "vel") == 0) {
        if (narg < 3) error->all(FLERR, "fix_modify (fix wall/egg): vel needs VX VY");
        vel_[0].parse(error, style + "vel VX", arg[1], NumberRange::kFinite);
        vel_[1].parse(error, style + "vel VY", arg[2], NumberRange::kFinite);
        vel_[0].init(lmp, style + "vel VX");
        vel_[1].init(lmp, style + "vel VY");
        moving_ = true;
        servo_paused_ = true;
        return 3;
    }
    if (std::strcmp(arg[0], "servo") == 0) {
        if (narg < 2 || (std::strcmp(arg[1], "on") != 0 && std::strcmp(arg[1], "off") != 0))
            error->all(FLERR, "fix_modify (fix wall/egg): servo on or servo off");
        const bool on = std::strcmp(arg[1], "on") == 0;
        if (on && !servo_.on) error->all(FLERR, "fix_modify (fix wall/egg): this wall has no servo (fix ... servo target_val ...)");
        servo_paused_ = !on;
        moving_ = false;
        v_[0] = v_[1] = 0.0;
        return 2;
    }
    if (std::strcmp(arg[0], "target_val") == 0) {
        if (narg < 2 || !servo_.on) error->all(FLERR, "fix_modify (fix wall/egg): target_val S, for a servo wall");
        servo_.target.parse(error, style + "target_val", arg[1], NumberRange::kPositive);
        servo_.target.init(lmp, style + "target_val");
        return 2;
    }
    return 0;
}

FixWallEgg::~FixWallEgg()
{
    atom->delete_callback(id, 0);
    atom->delete_callback(id, 1);
    memory->destroy(shear_);
}

int FixWallEgg::setmask() { return INITIAL_INTEGRATE | POST_FORCE; }

void FixWallEgg::init()
{
    pair_ = find_pair_egg(lmp, "fix wall/egg");
    vel_[0].init(lmp, "fix wall/egg: vel VX");
    vel_[1].init(lmp, "fix wall/egg: vel VY");
    servo_.target.init(lmp, "fix wall/egg: servo target_val");
    length_.init(lmp, "fix wall/egg: length");
}

void FixWallEgg::setup(int vflag)
{
    post_force(vflag);
    if (servo_.on && !servo_paused_) servo_velocity();
}

// The walls move first in a step, as the eggs do: by the set velocity (a
// variable read now) or the servo's (from the last step's force).
void FixWallEgg::initial_integrate(int)
{
    if (moving_) {
        v_[0] = vel_[0].value(lmp);
        v_[1] = vel_[1].value(lmp);
    }
    shift_[0] += update->dt * v_[0];
    shift_[1] += update->dt * v_[1];
}

void FixWallEgg::normal_of(const Wall &w, double n[2]) const
{
    if (w.kind == Kind::kLine) {
        n[0] = w.q[0];
        n[1] = w.q[1];
        return;
    }
    const double dx = w.q[0] - w.p[0], dy = w.q[1] - w.p[1], len = std::hypot(dx, dy);
    n[0] = -dy / len;
    n[1] = dx / len;
}

double FixWallEgg::normal_force() const
{
    double n[2];
    normal_of(walls_[0], n);
    return -(force_all_[0] * n[0] + force_all_[1] * n[1]);
}

double FixWallEgg::length()
{
    if (has_length_) return length_.value(lmp);
    if (nwalls_ == 1 && walls_[0].kind == Kind::kSegment)
        return std::hypot(walls_[0].q[0] - walls_[0].p[0], walls_[0].q[1] - walls_[0].p[1]);
    return 0.0;
}

void FixWallEgg::post_force(int)
{
    double **x = atom->x, **v = atom->v, **omega = atom->omega;
    double **f = atom->f, **torque = atom->torque;
    const double *rmass = atom->rmass, *theta = pair_->theta();
    const int *type = atom->type, *mask = atom->mask;
    const bool advance = !update->setupflag;
    ForceLaw law = pair_->law();
    if (has_mu_) law.mu = mu_;
    energy_ = 0.0;
    force_mine_[0] = force_mine_[1] = 0.0;
    contacts_.clear();
    for (int w = 0; w < nwalls_; w++) {
        const Wall &wall = walls_[w];
        // the wall where it is now
        const double p[2] = {wall.p[0] + shift_[0], wall.p[1] + shift_[1]};
        const double q[2] = {wall.kind == Kind::kSegment ? wall.q[0] + shift_[0] : wall.q[0],
                             wall.kind == Kind::kSegment ? wall.q[1] + shift_[1] : wall.q[1]};
        for (int i = 0; i < atom->nlocal; i++) {
            if (!(mask[i] & groupbit)) continue;
            const egg_shape &s = pair_->shape(type[i]);
            const egg_pose pose = {x[i][0], x[i][1], theta[i]};
            double *shear = &shear_[i][2 * w];
            egg_contact c;
            c.touching = 0;
            int status = EGG_OK;
            if (wall.kind == Kind::kLine) {
                // the bounding circle first: most eggs are far from every wall
                const double gap = (x[i][0] - p[0]) * q[0] + (x[i][1] - p[1]) * q[1];
                if (gap < 0.0) behind(i, wall);
                if (gap < s.rcheck) status = egg_wall_query(&s, &pose, p, q, &pair_->options(), &c);
            } else {
                status = egg_segment_query(&s, &pose, p, q, &pair_->options(), &c);
            }
            if (status == EGG_EINVAL)
                stop_one(lmp, FLERR, "fix wall/egg: the wall query refused an egg (a position or angle not finite?)");
            if (!c.touching) {
                if (advance) shear[0] = shear[1] = 0.0;
                continue;
            }
            const Body bi = {{x[i][0], x[i][1]}, {v[i][0], v[i][1]}, omega[i][2]};
            const Body body = {{c.p2[0], c.p2[1]}, {v_[0], v_[1]}, 0.0};
            const double en[2] = {-c.normal[0], -c.normal[1]};  // from the wall into the egg
            const PairForce pf = contact_force(law, en, c.point, c.overlap, bi, body, rmass[i], update->dt, shear, advance);
            energy_ += spring_energy(law, c.overlap, shear);
            f[i][0] += pf.f[0];
            f[i][1] += pf.f[1];
            torque[i][2] += pf.torque_i;
            force_mine_[0] -= pf.f[0];
            force_mine_[1] -= pf.f[1];
            WallContact wc;
            wc.i = i;
            wc.contact = c;
            wc.f[0] = pf.f[0];
            wc.f[1] = pf.f[1];
            wc.fn = pf.fn;
            wc.ft = pf.f[0] * -en[1] + pf.f[1] * en[0];
            contacts_.push_back(wc);
        }
    }
    reduced_at_ = -1;  // (a new force: the next reader reduces it)
    if (servo_.on && !servo_paused_ && advance) servo_velocity();
}

void FixWallEgg::reduce_force()
{
    if (reduced_at_ == update->ntimestep) return;
    MPI_Allreduce(force_mine_, force_all_, 2, MPI_DOUBLE, MPI_SUM, world);
    reduced_at_ = update->ntimestep;
}

// LIGGGHTS' servo law (its fix mesh/surface/stress/servo, PID on the
// relative error of the force): v = vel_max (kp e + ki sum(e dt) + kd de/dt)
// / target along the wall's normal, capped at vel_max, the integral held
// back while capped (anti-windup).  e = target - the eggs' normal force
// (its mean over two steps).
void FixWallEgg::servo_velocity()
{
    reduce_force();
    double n[2];
    normal_of(walls_[0], n);
    const double force = normal_force();
    const double target = servo_.target.value(lmp) * length();
    if (!(target > 0.0)) stop_one(lmp, FLERR, "fix wall/egg: servo target_val times the length must be positive");
    const double dt = update->dt;
    if (update->setupflag || !have_last_force_) {
        last_force_ = force;
        have_last_force_ = true;
        if (update->setupflag) return;  // (the set-up only reads the force)
    }
    // The error of the mean force of this step and the last: the wall's own
    // damping (gamman times its speed) feeds its speed back into the force
    // within one step, which can lock a servo into an oscillation of period
    // two; the mean does not see it (stable up to twice the gain).
    const double error = target - 0.5 * (force + last_force_);
    error_sum_ += error * dt;
    const double rate = -(force - last_force_) / dt;
    last_force_ = force;
    double speed = servo_.vel_max * (servo_.kp * error + servo_.ki * error_sum_ + servo_.kd * rate) / target;
    if (std::fabs(speed) > servo_.vel_max) {
        speed = std::copysign(servo_.vel_max, speed);
        if (servo_.ki > 0.0) error_sum_ = (std::copysign(target, speed) - servo_.kp * error) / servo_.ki;
    }
    v_[0] = speed * n[0];
    v_[1] = speed * n[1];
}

// An egg whose mass centre has crossed a line wall is not pushed back: the
// run stops.  Such an egg has overlapped the wall by half its size or more,
// so the time step or the stiffness does not fit its speed, and a wall
// force from there on would be a guess.  (A segment is two-sided.)
void FixWallEgg::behind(int i, const Wall &w) const
{
    const double *v = atom->v[i];
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "fix wall/egg: egg %ld (atom ID) has its mass centre behind the wall %s, moving at "
                  "%g m/s: the time step is too long or kn too small for that speed",
                  static_cast<long>(atom->tag[i]), w.name.c_str(), std::sqrt(v[0] * v[0] + v[1] * v[1]));
    stop_one(lmp, FLERR, msg);
}

double FixWallEgg::compute_scalar()
{
    double all = 0.0;
    MPI_Allreduce(&energy_, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
}

double FixWallEgg::compute_vector(int k)
{
    double n[2];
    normal_of(walls_[0], n);
    if (k < 4) reduce_force();
    switch (k) {
    case 0: return force_all_[0];
    case 1: return force_all_[1];
    case 2: return normal_force();
    case 3: {
        const double len = length();
        return len > 0.0 ? normal_force() / len : 0.0;
    }
    case 4: return walls_[0].p[0] + shift_[0];
    case 5: return walls_[0].p[1] + shift_[1];
    default: return v_[0] * n[0] + v_[1] * n[1];
    }
}

void FixWallEgg::grow_arrays(int nmax) { memory->grow(shear_, nmax, 2 * kMaxWalls, "wall/egg:shear"); }

void FixWallEgg::copy_arrays(int i, int j, int) { std::memcpy(shear_[j], shear_[i], sizeof(double) * 2 * kMaxWalls); }

void FixWallEgg::set_arrays(int i)
{
    for (int k = 0; k < 2 * kMaxWalls; k++) shear_[i][k] = 0.0;
}

int FixWallEgg::pack_exchange(int i, double *buf)
{
    for (int k = 0; k < 2 * kMaxWalls; k++) buf[k] = shear_[i][k];
    return 2 * kMaxWalls;
}

int FixWallEgg::unpack_exchange(int nlocal, double *buf)
{
    for (int k = 0; k < 2 * kMaxWalls; k++) shear_[nlocal][k] = buf[k];
    return 2 * kMaxWalls;
}

// The restart file keeps the walls' motion and the servo's state (global)
// and every egg's wall springs (per atom), so that a run continues exactly.
namespace {
constexpr int kGlobalState = 7;
}

void FixWallEgg::write_restart(FILE *fp)
{
    if (comm->me != 0) return;
    const double state[kGlobalState] = {shift_[0], shift_[1], v_[0], v_[1], error_sum_, last_force_,
                                        have_last_force_ ? 1.0 : 0.0};
    const int size = kGlobalState * sizeof(double);
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(state, sizeof(double), kGlobalState, fp);
}

void FixWallEgg::restart(char *buf)
{
    double state[kGlobalState];
    std::memcpy(state, buf, sizeof state);
    shift_[0] = state[0];
    shift_[1] = state[1];
    v_[0] = state[2];
    v_[1] = state[3];
    error_sum_ = state[4];
    last_force_ = state[5];
    have_last_force_ = state[6] != 0.0;  // (a stage set by fix_modify is the input's to give again)
}

int FixWallEgg::pack_restart(int i, double *buf)
{
    buf[0] = 2 * kMaxWalls + 1;
    for (int k = 0; k < 2 * kMaxWalls; k++) buf[1 + k] = shear_[i][k];
    return 2 * kMaxWalls + 1;
}

void FixWallEgg::unpack_restart(int nlocal, int nth)
{
    const double *record = restart_record(lmp, nlocal, nth);
    for (int k = 0; k < 2 * kMaxWalls; k++) shear_[nlocal][k] = record[k];
}

}  // namespace egg_host
