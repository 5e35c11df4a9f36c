#pragma once
// Verlet lists that keep the contact history next to each candidate pair, in
// structure-of-arrays form. A pair is listed when its gap is below the skin; its history is
// zero until the bodies touch and is reset when they separate.
//
// The pairs are ordered by `first` and cut into chunks of whole layers of the cell grid
// (pair_chunks.hpp) so that the force loop can run chunks in parallel without two threads
// ever writing the same particle.
#include <cstdint>
#include <vector>

#include "grainlab/boundary/periodic_box.hpp"
#include "grainlab/contact/contact_state.hpp"
#include "grainlab/neighbor/pair_chunks.hpp"

namespace grainlab::neighbor {

struct PairContacts {
    std::vector<std::uint32_t> first;        // storage index of body i
    std::vector<std::uint32_t> second;       // storage index of body j
    std::vector<boundary::ImageCode> image;  // periodic image of j relative to i
    std::vector<contact::ContactHistory> history;
    // Frictional dissipation of each pair since its bodies last touched (paper 002, eq 30),
    // kept only while a stage asks for it (rose diagrams of dissipation), otherwise empty:
    // the ledger itself needs only each step's sum.
    std::vector<double> friction_total;
    bool tracking_friction = false;  // friction_total is sized with the list while set
    PairChunks chunks;

    std::size_t size() const { return first.size(); }
    void clear() {
        first.clear();
        second.clear();
        image.clear();
        history.clear();
        friction_total.clear();
        chunks = {};
    }
    // Releases spare capacity after a build: the lists are sized exactly until the next one.
    void shrink_to_fit() {
        first.shrink_to_fit();
        second.shrink_to_fit();
        image.shrink_to_fit();
        history.shrink_to_fit();
        friction_total.shrink_to_fit();
    }

    void add(std::uint32_t i, std::uint32_t j, boundary::ImageCode c) {
        first.push_back(i);
        second.push_back(j);
        image.push_back(c);
        history.push_back({});
    }
    std::size_t bytes() const {
        return first.capacity() * sizeof(std::uint32_t) * 2 +
               image.capacity() * sizeof(boundary::ImageCode) +
               history.capacity() * sizeof(contact::ContactHistory) +
               friction_total.capacity() * sizeof(double) + chunks.bytes();
    }
};

// Particle-wall candidates. A wall made of features (a mesh) lists one candidate per
// (particle, wall, facet) within reach, the candidates of one (particle, wall) contiguous and
// ascending by feature; other shapes list feature 0.
struct WallContacts {
    std::vector<std::uint32_t> particle;  // storage index
    std::vector<std::uint16_t> wall;      // index into the simulation's walls of one shape
    std::vector<std::uint32_t> feature;   // facet of a mesh, 0 otherwise
    std::vector<contact::ContactHistory> history;

    std::size_t size() const { return particle.size(); }
    void clear() {
        particle.clear();
        wall.clear();
        feature.clear();
        history.clear();
    }
    void add(std::uint32_t i, std::uint16_t w, std::uint32_t f = 0) {
        particle.push_back(i);
        wall.push_back(w);
        feature.push_back(f);
        history.push_back({});
    }
    std::size_t bytes() const {
        return particle.capacity() * sizeof(std::uint32_t) +
               wall.capacity() * sizeof(std::uint16_t) +
               feature.capacity() * sizeof(std::uint32_t) +
               history.capacity() * sizeof(contact::ContactHistory);
    }
};

}  // namespace grainlab::neighbor
