// What every physics step does around Bullet's own step: start the jumps
// that are due, push deep overlaps back out (post-stabilisation), read the
// contacts (deepest penetration; who stands on whom), check every body (NaN,
// escape, speed) and sample its velocity. O(bodies + contacts), no allocation.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "physics/physics_world_impl.h"

namespace tribbles {

using namespace physics_detail;

void PhysicsWorld::Impl::start_jumps(double now) {
    if (!jumps.enabled()) return;
    const btScalar settle2 = btScalar(desc.jumps.settle_speed * desc.jumps.settle_speed);
    for (int i = 0; i < tribbles; ++i) {
        if (!supported[std::size_t(i)] || covered[std::size_t(i)] || !jumps.due(i, now)) continue;
        btRigidBody* b = bodies[std::size_t(i)].get();
        const btVector3 v = b->getLinearVelocity();
        if (v.length2() > settle2) continue; // still rolling or bouncing: jump once settled
        const btVector3 nv = v + to_bt(jumps.take_off(i, now, cur_pos[std::size_t(i)], room, beat));
        injected += 0.5 * mass[std::size_t(i)] * double(nv.length2() - v.length2());
        b->activate(true);
        b->setLinearVelocity(nv); // the impulse m * dv, applied as the velocity it produces
        ++stats.jumps;
    }
}

void PhysicsWorld::Impl::project_overlaps() {
    // Post-stabilisation: Bullet's sphere-sphere pairs have no speculative
    // margin, so a 5 m/s impact at 120 Hz sinks 4 cm into its partner before
    // any solver sees it. Overlap beyond kProjectionSlop is pushed out here,
    // positions only and weighted by inverse mass; velocities stay, so the
    // next step's solver still sees the impact and bounces it. Every pair
    // that can meet within a step has a manifold already: with continuous
    // mode on, Bullet's AABBs span the current and the predicted pose.
    const int manifolds = dispatcher->getNumManifolds();
    for (int pass = 0; pass < kProjectionPasses; ++pass)
    for (int k = 0; k < manifolds; ++k) {
        const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(k);
        int a = m->getBody0()->getUserIndex(), b = m->getBody1()->getUserIndex();
        if (a < 0) std::swap(a, b);
        if (a < 0) continue;
        btRigidBody* ba = bodies[std::size_t(a)].get();
        btRigidBody* bb = b >= 0 ? bodies[std::size_t(b)].get() : nullptr;
        if (!ba->isActive() && (!bb || !bb->isActive())) continue; // asleep: nothing moved
        const glm::dvec3 pa = to_glm(ba->getWorldTransform().getOrigin());
        const double ra = radius[std::size_t(a)];
        glm::dvec3 dir(0, 1, 0);
        double depth = 0;
        if (bb) {
            const glm::dvec3 d = pa - to_glm(bb->getWorldTransform().getOrigin());
            const double len = glm::length(d);
            depth = ra + radius[std::size_t(b)] - len;
            if (len > 1e-9) dir = d / len;
        } else {
            const Plane& plane = planes[std::size_t(-2 - b)];
            dir = plane.normal;
            depth = ra - (glm::dot(plane.normal, pa) - plane.offset);
        }
        if (depth <= kProjectionSlop) continue;
        const double wa = inv_mass[std::size_t(a)], wb = bb ? inv_mass[std::size_t(b)] : 0.0;
        if (wa + wb <= 0) continue;
        const double push = depth - kProjectionSlop;
        ba->getWorldTransform().setOrigin(to_bt(pa + dir * (push * wa / (wa + wb))));
        ba->activate();
        if (bb && wb > 0) {
            const glm::dvec3 pb = to_glm(bb->getWorldTransform().getOrigin());
            bb->getWorldTransform().setOrigin(to_bt(pb - dir * (push * wb / (wa + wb))));
            bb->activate();
        }
        ++stats.projections;
    }
}

void PhysicsWorld::Impl::scan_contacts() {
    std::fill(supported.begin(), supported.end(), std::uint8_t(0));
    std::fill(covered.begin(), covered.end(), std::uint8_t(0));
    btScalar least = 0;
    auto stands_on = [&](int top, int bottom) {
        if (top >= 0 && top < tribbles) supported[std::size_t(top)] = 1;
        if (bottom >= 0 && bottom < tribbles && top >= 0) covered[std::size_t(bottom)] = 1;
    };
    const int manifolds = dispatcher->getNumManifolds();
    for (int k = 0; k < manifolds; ++k) {
        const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(k);
        const int a = m->getBody0()->getUserIndex(), b = m->getBody1()->getUserIndex();
        for (int c = 0; c < m->getNumContacts(); ++c) {
            const btManifoldPoint& pt = m->getContactPoint(c);
            const btScalar distance = pt.getDistance();
            least = std::min(least, distance);
            if (distance > kTouching) continue;
            // m_normalWorldOnB points from body 1 towards body 0.
            const btScalar ny = pt.m_normalWorldOnB.y();
            if (ny > btScalar(0.5)) stands_on(a, b);
            else if (ny < btScalar(-0.5)) stands_on(b, a);
        }
    }
    deepest = least < 0 ? -double(least) : 0.0;
    stats.max_penetration = std::max(stats.max_penetration, deepest);
}

void PhysicsWorld::Impl::check_bodies() {
    int awake = 0;
    const double ccd_motion2 = kCcdFraction * kCcdFraction / (dt * dt);
    for (int i = 0; i < int(bodies.size()); ++i) {
        btRigidBody* b = bodies[std::size_t(i)].get();
        const bool active = b->isActive();
        // Asleep and already sampled to zero: nothing moved, nothing to do.
        if (!active && history[std::size_t(i)].all_zero()) continue;
        const btTransform& tr = b->getWorldTransform();
        const btQuaternion q = tr.getRotation();
        const btVector3& v = b->getLinearVelocity();
        if (!finite(tr.getOrigin()) || !finite(q) || !finite(v) || !finite(b->getAngularVelocity())) {
            ++stats.nan_count;
            reset_body(i);
            continue;
        }
        const glm::dvec3 p = to_glm(tr.getOrigin());
        if (!room.contains(glm::vec3(p))) {
            ++stats.escaped;
            reset_body(i);
            continue;
        }
        cur_pos[std::size_t(i)] = p;
        cur_rot[std::size_t(i)] = to_glm(q);
        history[std::size_t(i)].push(active ? glm::vec3(to_glm(v)) : glm::vec3(0));
        if (i >= tribbles) continue; // the special tribble's speed is scripted
        const double speed2 = double(v.length2());
        stats.max_speed = std::max(stats.max_speed, std::sqrt(speed2));
        if (desc.ccd && speed2 > ccd_motion2 * radius[std::size_t(i)] * radius[std::size_t(i)]) ++stats.ccd_bodies;
        awake += active;
    }
    stats.awake_sum += tribbles ? double(awake) / tribbles : 0.0;
}

void PhysicsWorld::Impl::reset_body(int i) {
    // Back in, under the lid above where it started, at rest: a lost body
    // is counted, never left to poison its neighbours or fall for ever.
    const std::size_t k = std::size_t(i);
    const glm::dvec3 p(spawn[k].x, room.lid_height - radius[k] - 0.05, spawn[k].z);
    btRigidBody* b = bodies[k].get();
    btTransform tr;
    tr.setIdentity();
    tr.setOrigin(to_bt(p));
    b->setWorldTransform(tr);
    b->setInterpolationWorldTransform(tr);
    b->setLinearVelocity(btVector3(0, 0, 0));
    b->setAngularVelocity(btVector3(0, 0, 0));
    b->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    b->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    b->clearForces();
    b->activate(true);
    prev_pos[k] = cur_pos[k] = p;
    prev_rot[k] = cur_rot[k] = glm::dquat(1, 0, 0, 0);
    history[k].clear();
}

} // namespace tribbles
