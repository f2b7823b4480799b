//! Helpers for the finite-element wheel tests.

use std::collections::HashMap;

use railnoise::wheel::fe::{mesh, HubBoundary, Mesh, ModalOptions, WheelSection};
use railnoise::wheel::{ModalWheel, ModeFamily};

pub fn options(max_order: u32, frequency_limit: f64, hub: HubBoundary) -> ModalOptions {
    ModalOptions {
        max_order,
        frequency_limit,
        hub,
        ..ModalOptions::default()
    }
}

pub fn preset_mesh(element_size: f64) -> Mesh {
    mesh(
        &WheelSection::uic_920_freight().outline().unwrap(),
        element_size,
    )
    .unwrap()
}

/// Frequencies [Hz] of the modes of order `n` in `family`, ascending.
pub fn frequencies(wheel: &ModalWheel, n: u32, family: ModeFamily) -> Vec<f64> {
    wheel
        .modes
        .iter()
        .filter(|m| m.order == n && m.family == family)
        .map(|m| m.natural_frequency)
        .collect()
}

/// A 2 × 2 patch of distorted nine-node elements on [0.3, 0.5] × [0, 0.2] m: the central
/// corner node and the mid-edge corner nodes are moved, edges stay straight.
pub fn distorted_patch() -> Mesh {
    let corner = |i: usize, j: usize| -> [f64; 2] {
        let moved: HashMap<(usize, usize), [f64; 2]> = [
            ((1, 1), [0.42, 0.09]),
            ((1, 0), [0.37, 0.0]),
            ((2, 1), [0.5, 0.13]),
            ((1, 2), [0.41, 0.2]),
            ((0, 1), [0.3, 0.08]),
        ]
        .into_iter()
        .collect();
        moved
            .get(&(i, j))
            .copied()
            .unwrap_or([0.3 + 0.1 * i as f64, 0.1 * j as f64])
    };
    let mut nodes: Vec<[f64; 2]> = Vec::new();
    let mut index: HashMap<[u64; 2], usize> = HashMap::new();
    let mut node = |p: [f64; 2], nodes: &mut Vec<[f64; 2]>| {
        *index
            .entry([p[0].to_bits(), p[1].to_bits()])
            .or_insert_with(|| {
                nodes.push(p);
                nodes.len() - 1
            })
    };
    let mid = |a: [f64; 2], b: [f64; 2]| [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
    let mut elements = Vec::new();
    for i in 0..2 {
        for j in 0..2 {
            let c = [
                corner(i, j),
                corner(i + 1, j),
                corner(i + 1, j + 1),
                corner(i, j + 1),
            ];
            let centre = [
                c.iter().map(|p| p[0]).sum::<f64>() / 4.0,
                c.iter().map(|p| p[1]).sum::<f64>() / 4.0,
            ];
            let points = [
                c[0],
                c[1],
                c[2],
                c[3],
                mid(c[0], c[1]),
                mid(c[1], c[2]),
                mid(c[2], c[3]),
                mid(c[3], c[0]),
                centre,
            ];
            elements.push(points.map(|p| node(p, &mut nodes)));
        }
    }
    Mesh {
        nodes,
        elements,
        contact_node: 0,
        bore_nodes: Vec::new(),
        surface_nodes: Vec::new(),
    }
}
