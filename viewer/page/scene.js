// The three.js scene of a page's data: one group per body (its shapes in the body's frame), one
// tube per muscle (a cylinder per path segment and a ball at each inner point, unlit, so that its
// colour on screen is exactly the colour map's), one arrow per ring force. setFrame() places
// everything as the data says for one frame of one run; nothing is computed but drawing.

import * as THREE from 'three';
import { colorOf, fraction } from './colormaps.js';
import { bodyPose, musclePoint, segment } from './pose.js';

const MUSCLE_RADIUS = 0.001; // m
const MUSCLE_COLOR = [0.75, 0.16, 0.16]; // quantity "none"
const ARROW_COLOR = [0.0, 0.62, 0.25];
const ARROW_RADIUS = 0.0009; // m

function srgb(color, rgb) {
    return color.setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
}

// a shape's geometry in its own frame S (capsules, cylinders and tori along z)
function shapeGeometry(s) {
    let g;
    switch (s.shape) {
        case 'sphere':
            return new THREE.SphereGeometry(s.radius, 24, 16);
        case 'ellipsoid':
            g = new THREE.SphereGeometry(1, 24, 16);
            g.scale(s.radii[0], s.radii[1], s.radii[2]);
            return g;
        case 'box':
            return new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]);
        case 'capsule':
            g = new THREE.CapsuleGeometry(s.radius, s.length, 6, 16);
            return g.rotateX(Math.PI / 2); // y -> z
        case 'cylinder':
            g = new THREE.CylinderGeometry(s.radius, s.radius, s.length, 24);
            return g.rotateX(Math.PI / 2);
        case 'torus':
            return new THREE.TorusGeometry(s.radius, s.tubeRadius, 12, 32);
        case 'mesh':
            g = new THREE.BufferGeometry();
            g.setAttribute('position', new THREE.Float32BufferAttribute(s.mesh.positions, 3));
            g.setIndex(s.mesh.indices);
            g = g.toNonIndexed();
            g.computeVertexNormals();
            return g;
        default:
            throw new Error(`unknown shape '${s.shape}'`);
    }
}

function shapeMaterial(s) {
    const m = new THREE.MeshLambertMaterial({ flatShading: s.shape === 'mesh' || s.shape === 'box' });
    srgb(m.color, s.color);
    if (s.opacity < 1) {
        m.transparent = true;
        m.opacity = s.opacity;
        m.depthWrite = false;
    }
    return m;
}

export class ModelScene {
    constructor(data) {
        this.data = data;
        const model = data.model;
        this.scene = new THREE.Scene();
        this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
        // a head light: the camera carries it, so that every view is lit from the front
        this.light = new THREE.DirectionalLight(0xffffff, 1.6);
        this.light.position.set(0.3, 0.5, 1);

        this.bodies = model.bodies.map((name) => {
            const group = new THREE.Group();
            group.name = name;
            this.scene.add(group);
            return group;
        });
        this.shapes = model.shapes.map((s) => {
            const mesh = new THREE.Mesh(shapeGeometry(s), shapeMaterial(s));
            mesh.position.set(...s.position);
            mesh.quaternion.set(...s.quaternion);
            mesh.name = s.origin;
            this.bodies[s.body].add(mesh);
            return mesh;
        });

        // muscles: unlit tubes of segments and joints
        this.totalPoints = model.muscles.reduce((n, m) => n + m.points, 0);
        const cylinder = new THREE.CylinderGeometry(1, 1, 1, 16, 1, true);
        const ball = new THREE.SphereGeometry(1, 16, 12);
        let offset = 0;
        this.muscles = model.muscles.map((m) => {
            const material = new THREE.MeshBasicMaterial();
            const group = new THREE.Group();
            group.name = m.name;
            const segments = [], joints = [];
            for (let k = 0; k + 1 < m.points; ++k) {
                const c = new THREE.Mesh(cylinder, material);
                segments.push(c);
                group.add(c);
            }
            for (let k = 0; k < m.points; ++k) {
                const b = new THREE.Mesh(ball, material);
                b.scale.setScalar(MUSCLE_RADIUS);
                joints.push(b);
                group.add(b);
            }
            this.scene.add(group);
            const muscle = { name: m.name, offset, points: m.points, material, group, segments, joints };
            offset += m.points;
            return muscle;
        });

        // ring forces: a shaft and a head each
        const shaft = new THREE.CylinderGeometry(1, 1, 1, 12);
        const head = new THREE.ConeGeometry(1, 1, 16);
        this.arrows = model.rings.map((r) => {
            // drawn over everything: a ring force acts at the ring's centre, inside the finger
            const material = new THREE.MeshBasicMaterial({ depthTest: false, depthWrite: false });
            srgb(material.color, ARROW_COLOR);
            const group = new THREE.Group();
            group.name = `force on ${r.name}`;
            const s = new THREE.Mesh(shaft, material);
            const h = new THREE.Mesh(head, material);
            s.renderOrder = h.renderOrder = 10;
            group.add(s, h);
            this.scene.add(group);
            return { group, shaft: s, head: h };
        });
    }

    /** Counts of what was built, for tests and the page's report. */
    counts() {
        return {
            bodies: this.bodies.length,
            shapes: this.shapes.length,
            muscles: this.muscles.length,
            muscleSegments: this.muscles.reduce((n, m) => n + m.segments.length, 0),
            rings: this.arrows.length,
        };
    }

    /**
     * The colour (sRGB, 0-1) muscle `i` has at `frame` of `run` for `quantity` and `colormap`,
     * the colour bar running from range.min to range.max (default: the data's for the quantity).
     */
    muscleColor(run, i, frame, quantity, colormap, range) {
        if (quantity === 'none' || !run[quantityKey(quantity)] || !run[quantityKey(quantity)].length)
            return MUSCLE_COLOR;
        const q = range || this.data.quantities[quantity];
        const v = run[quantityKey(quantity)][i][frame];
        return colorOf(colormap, fraction(v === null ? NaN : v, q.min, q.max));
    }

    /** Everything where `run` has it at `frame`. */
    setFrame(run, frame, quantity, colormap, range) {
        const nb = this.bodies.length;
        this.bodies.forEach((g, b) => {
            const X = bodyPose(run.bodyPoses, nb, frame, b);
            g.position.set(...X.p);
            g.quaternion.set(...X.q);
        });
        this.muscles.forEach((m, i) => {
            srgb(m.material.color, this.muscleColor(run, i, frame, quantity, colormap, range));
            const points = [];
            for (let k = 0; k < m.points; ++k)
                points.push(musclePoint(run.musclePoints, this.totalPoints, m.offset, frame, k));
            m.joints.forEach((j, k) => j.position.set(...points[k]));
            m.segments.forEach((c, k) => {
                const s = segment(points[k], points[k + 1]);
                c.position.set(...s.p);
                c.quaternion.set(...s.q);
                c.scale.set(MUSCLE_RADIUS, Math.max(s.length, 1e-9), MUSCLE_RADIUS);
            });
        });
        const scale = this.data.forceScale;
        this.arrows.forEach((a, r) => {
            const i = 3 * (frame * this.arrows.length + r);
            const c = run.ringCentres.slice(i, i + 3);
            const f = run.ringForces.slice(i, i + 3);
            const tip = c.map((v, k) => v + scale * f[k]);
            const s = segment(c, tip);
            // the head 4 mm long (shorter for a short arrow), the shaft the rest
            const head = Math.min(0.004, 0.5 * s.length);
            a.group.visible = s.length > 1e-5;
            a.group.position.set(...c);
            a.group.quaternion.set(...s.q);
            a.shaft.scale.set(ARROW_RADIUS, Math.max(s.length - head, 1e-9), ARROW_RADIUS);
            a.shaft.position.set(0, (s.length - head) / 2, 0);
            a.head.scale.set(2.5 * ARROW_RADIUS, Math.max(head, 1e-9), 2.5 * ARROW_RADIUS);
            a.head.position.set(0, s.length - head / 2, 0);
        });
    }

    /** The bounding sphere of the bodies' shapes at the current frame: {center, radius}. */
    boundingSphere() {
        const box = new THREE.Box3();
        this.bodies.forEach((g) => box.expandByObject(g));
        const sphere = new THREE.Sphere();
        box.getBoundingSphere(sphere);
        return sphere;
    }
}

/** The run's key of a quantity. */
export function quantityKey(quantity) {
    return quantity === 'normalized_force' ? 'normalizedForce' : quantity;
}
