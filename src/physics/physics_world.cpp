// The Bullet side of PhysicsWorld: btDiscreteDynamicsWorld with a sweep-and-
// prune broadphase and the sequential-impulse solver, split-impulse position
// correction (pushes bodies apart without adding kinetic energy), swept-sphere
// CCD for bodies that move more than half their radius in a step, and
// Bullet's sleeping. This file builds the world and steps it; the per-step
// bookkeeping passes are in step_passes.cpp.
#include <algorithm>
#include <chrono>
#include <cmath>

#include "physics/physics_world_impl.h"
#include "physics/spawn_layout.h"

namespace tribbles {

using namespace physics_detail;

bool PhysicsWorld::Impl::init(const PhysicsDesc& d, std::string* error) {
    desc = d;
    room = d.room;
    tribbles = std::max(0, d.tribbles);
    if (!(d.hz > 0) || !std::isfinite(d.hz)) {
        *error = "physics: the step rate must be a positive number of Hz";
        return false;
    }
    dt = 1.0 / d.hz;
    gDeactivationTime = kDeactivationTime;
    if (d.scripted) {
        scripted.emplace();
        if (!scripted->init(*d.scripted, room, error)) return false;
    }

    std::vector<KeepClear> keep_clear = d.keep_clear;
    if (scripted) keep_clear.push_back({scripted->position(), scripted->radius() + 0.1});
    const SpawnLayout layout = spawn_tribbles(d.seed, tribbles, room, d.material, keep_clear);
    // More tribbles than fit under the lid: the (invisible) lid goes up.
    room.lid_height = std::max(room.lid_height, float(layout.top) + 0.5f);
    // Pools sized to the scene, so a crowd's contacts never spill over into
    // per-step heap allocation.
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = std::max(4096, 8 * tribbles);
    info.m_defaultMaxCollisionAlgorithmPoolSize = std::max(4096, 16 * tribbles);
    config = std::make_unique<btDefaultCollisionConfiguration>(info);
    dispatcher = std::make_unique<btCollisionDispatcher>(config.get());
    // Sweep and prune over the room's known bounds: its handles are allocated
    // once, where the dynamic AABB tree allocates a node on every move.
    const float reach = room.wall_thickness + 1.0f;
    const glm::dvec3 world_lo(-room.half_width - reach, -room.floor_thickness - reach, -room.half_depth - reach);
    const glm::dvec3 world_hi(room.half_width + reach, room.lid_height + reach, room.half_depth + reach);
    broadphase = std::make_unique<btAxisSweep3>(to_bt(world_lo), to_bt(world_hi),
                                                (unsigned short)std::min(16000, tribbles + 64));
    solver = std::make_unique<btSequentialImpulseConstraintSolver>();
    world = std::make_unique<btDiscreteDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(), config.get());
    world->setGravity(btVector3(0, btScalar(-kGravity), 0));
    btContactSolverInfo& si = world->getSolverInfo();
    si.m_numIterations = std::max(1, d.solver_iterations);
    // Every penetrating contact is corrected by split impulse (a position
    // push that is forgotten after the step), never by Baumgarte velocity,
    // which would turn penetration into bounce energy.
    si.m_splitImpulse = 1;
    si.m_splitImpulsePenetrationThreshold = 0;
    // Continuous mode stays on even without CCD: it makes each moving body's
    // AABB span its current and predicted pose, so every pair that can meet
    // within the step has a manifold (project_overlaps relies on it). CCD
    // itself is the per-body swept-sphere threshold set in add_sphere.
    world->getDispatchInfo().m_useContinuous = true;
    world->setForceUpdateAllAabbs(false); // sleeping bodies keep their AABBs

    add_room();

    const int n = tribbles + (scripted ? 1 : 0);
    for (auto* v : {&radius, &mass, &inv_mass}) v->reserve(std::size_t(n));
    color.reserve(std::size_t(n));
    spawn.reserve(std::size_t(n));
    bodies.reserve(std::size_t(n));
    shapes.reserve(shapes.size() + std::size_t(n));
    for (int i = 0; i < tribbles; ++i) {
        const SpawnedTribble& t = layout.tribbles[std::size_t(i)];
        const double m = d.material.density * 4.0 / 3.0 * 3.14159265358979 * t.radius * t.radius * t.radius;
        add_sphere(t.radius, m, t.position, i);
        color.push_back(t.color);
    }
    if (scripted) {
        btRigidBody* b = add_sphere(scripted->radius(), 0, scripted->position(), tribbles);
        b->setCollisionFlags(b->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
        b->setActivationState(DISABLE_DEACTIVATION);
        color.push_back({0.93f, 0.9f, 0.84f}); // the pale one: easy to follow
    }
    prev_pos = cur_pos = spawn;
    prev_rot.assign(std::size_t(n), glm::dquat(1, 0, 0, 0));
    cur_rot = prev_rot;
    history.assign(std::size_t(n), VelocityHistory());
    supported.assign(std::size_t(tribbles), 0);
    covered.assign(std::size_t(tribbles), 0);
    jumps.init(d.seed, tribbles, d.jumps);
    return true;
}

void PhysicsWorld::Impl::add_room() {
    // The room's interior as six half-spaces: the inner faces of the boxes
    // the renderer draws (room.boxes()), the walls carried up to the
    // invisible lid. A plane has no far side to tunnel through or be pushed
    // out of, and sphere-plane contact is a dot product, not GJK.
    add_plane({0, 1, 0}, 0.0, kFloor);
    add_plane({1, 0, 0}, -room.half_width, kWall);
    add_plane({-1, 0, 0}, -room.half_width, kWall);
    add_plane({0, 0, 1}, -room.half_depth, kWall);
    add_plane({0, 0, -1}, -room.half_depth, kWall);
    add_plane({0, -1, 0}, -room.lid_height, kLid);
}

void PhysicsWorld::Impl::add_plane(const glm::dvec3& normal, double offset, const StaticMaterial& m) {
    shapes.push_back(std::make_unique<btStaticPlaneShape>(to_bt(normal), btScalar(offset)));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shapes.back().get());
    info.m_restitution = m.restitution;
    info.m_friction = m.friction;
    statics.push_back(std::make_unique<btRigidBody>(info));
    statics.back()->setUserIndex(-2 - int(planes.size()));
    planes.push_back({normal, offset});
    world->addRigidBody(statics.back().get());
}

btRigidBody* PhysicsWorld::Impl::add_sphere(double r, double m, const glm::dvec3& p, int index) {
    shapes.push_back(std::make_unique<btSphereShape>(btScalar(r)));
    btCollisionShape* shape = shapes.back().get();
    btVector3 inertia(0, 0, 0);
    if (m > 0) shape->calculateLocalInertia(btScalar(m), inertia);
    btRigidBody::btRigidBodyConstructionInfo info(btScalar(m), nullptr, shape, inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(to_bt(p));
    const TribbleMaterial& mat = desc.material;
    info.m_restitution = mat.restitution;
    info.m_friction = mat.friction;
    info.m_rollingFriction = mat.rolling_friction;
    info.m_spinningFriction = mat.spinning_friction;
    info.m_linearDamping = mat.linear_damping;
    info.m_angularDamping = mat.angular_damping;
    info.m_linearSleepingThreshold = kSleepLinear;
    info.m_angularSleepingThreshold = kSleepAngular;
    bodies.push_back(std::make_unique<btRigidBody>(info));
    btRigidBody* b = bodies.back().get();
    b->setUserIndex(index);
    if (desc.ccd) {
        b->setCcdMotionThreshold(btScalar(kCcdFraction * r));
        b->setCcdSweptSphereRadius(btScalar(r));
    }
    if (!desc.sleeping) b->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(b);
    radius.push_back(r);
    mass.push_back(m);
    inv_mass.push_back(m > 0 ? 1.0 / m : 0.0);
    spawn.push_back(p);
    return b;
}

PhysicsWorld::PhysicsWorld() : impl_(std::make_unique<Impl>()) {}
PhysicsWorld::~PhysicsWorld() = default;

bool PhysicsWorld::init(const PhysicsDesc& desc, std::string* error) { return impl_->init(desc, error); }

void PhysicsWorld::set_beat_energy(float energy) { impl_->beat = energy > 0 ? std::min(energy, 1.0f) : 0.0f; }

void PhysicsWorld::step() {
    Impl& s = *impl_;
    const auto start = std::chrono::steady_clock::now();
    const double now = double(s.steps) * s.dt;
    s.start_jumps(now);
    if (s.scripted) {
        // The kinematic body goes to where it is at the end of this step;
        // Bullet derives its velocity from the move, so pushes are right.
        const double yield = std::clamp((kYieldStop - s.deepest) / (kYieldStop - kYieldStart), 0.0, 1.0);
        s.scripted->advance(s.scripted->speed() * s.dt * yield);
        btTransform tr(to_bt(s.scripted->orientation()), to_bt(s.scripted->position()));
        s.bodies.back()->setWorldTransform(tr);
    }
    std::copy(s.cur_pos.begin(), s.cur_pos.end(), s.prev_pos.begin());
    std::copy(s.cur_rot.begin(), s.cur_rot.end(), s.prev_rot.begin());
    s.world->stepSimulation(btScalar(s.dt), 0); // 0 substeps: exactly one step of dt
    ++s.steps;
    if (s.desc.projection) s.project_overlaps();
    s.scan_contacts();
    s.check_bodies();
    s.stats.steps = s.steps;
    s.stats.step_ms.add(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
}

void PhysicsWorld::interpolate(double alpha, std::vector<BodyInstance>* out) const {
    const Impl& s = *impl_;
    out->resize(s.bodies.size());
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
        BodyInstance& o = (*out)[i];
        o.position = glm::vec3(glm::mix(s.prev_pos[i], s.cur_pos[i], alpha));
        o.orientation = glm::quat(glm::slerp(s.prev_rot[i], s.cur_rot[i], alpha));
        o.radius = float(s.radius[i]);
        o.color = s.color[i];
        o.velocity_mean = s.history[i].mean();
        o.id = std::uint32_t(i);
    }
}

double PhysicsWorld::step_seconds() const { return impl_->dt; }
double PhysicsWorld::sim_time() const { return double(impl_->steps) * impl_->dt; }
int PhysicsWorld::tribble_count() const { return impl_->tribbles; }
int PhysicsWorld::body_count() const { return int(impl_->bodies.size()); }
const glm::vec3& PhysicsWorld::velocity_mean(int i) const { return impl_->history[std::size_t(i)].mean(); }
double PhysicsWorld::injected_energy() const { return impl_->injected; }
double PhysicsWorld::deepest_contact() const { return impl_->deepest; }
const PhysicsStats& PhysicsWorld::stats() const { return impl_->stats; }
const Room& PhysicsWorld::room() const { return impl_->room; }
void PhysicsWorld::write_stats(JsonWriter& j) const {
    impl_->stats.write(j);
    j.value("tribbles", impl_->tribbles);
    j.value("scripted", bool(impl_->scripted));
    j.value("hz", 1.0 / impl_->dt);
    j.value("precision", precision());
    j.value("lid_height", double(impl_->room.lid_height));
}

const char* PhysicsWorld::precision() { return sizeof(btScalar) == sizeof(double) ? "double" : "float"; }

BodyState PhysicsWorld::body(int i) const {
    const Impl& s = *impl_;
    const btRigidBody* b = s.bodies[std::size_t(i)].get();
    BodyState out;
    out.position = to_glm(b->getWorldTransform().getOrigin());
    out.orientation = to_glm(b->getWorldTransform().getRotation());
    out.velocity = to_glm(b->getLinearVelocity());
    out.angular_velocity = to_glm(b->getAngularVelocity());
    out.radius = s.radius[std::size_t(i)];
    out.mass = s.mass[std::size_t(i)];
    out.awake = b->isActive();
    return out;
}

void PhysicsWorld::snapshot(std::vector<double>* out) const {
    out->clear();
    for (const auto& b : impl_->bodies) {
        const btTransform& tr = b->getWorldTransform();
        const btVector3 values[3] = {tr.getOrigin(), b->getLinearVelocity(), b->getAngularVelocity()};
        for (const btVector3& v : values) out->insert(out->end(), {double(v.x()), double(v.y()), double(v.z())});
        const btQuaternion q = tr.getRotation();
        out->insert(out->end(), {double(q.x()), double(q.y()), double(q.z()), double(q.w())});
    }
}

double PhysicsWorld::total_energy() const {
    const Impl& s = *impl_;
    double e = 0;
    for (int i = 0; i < s.tribbles; ++i) {
        const btRigidBody* b = s.bodies[std::size_t(i)].get();
        const double m = s.mass[std::size_t(i)], r = s.radius[std::size_t(i)];
        const double inertia = 0.4 * m * r * r; // solid sphere, as Bullet's btSphereShape
        e += 0.5 * m * double(b->getLinearVelocity().length2()) +
             0.5 * inertia * double(b->getAngularVelocity().length2()) +
             m * kGravity * double(b->getWorldTransform().getOrigin().y());
    }
    return e;
}

} // namespace tribbles
