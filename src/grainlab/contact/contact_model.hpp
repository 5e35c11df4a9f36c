#pragma once
// The contact law of a run with its per-material-pair parameters, chosen once per run.
// Dispatch happens outside the force loop (std::visit), never per contact.
#include <cstdint>
#include <variant>
#include <vector>

#include "grainlab/contact/hertz_mindlin_law.hpp"
#include "grainlab/contact/linear_law.hpp"
#include "grainlab/contact/material.hpp"
#include "grainlab/contact/plane_hertz_law.hpp"

namespace grainlab::contact {

using MaterialIndex = std::uint16_t;

template <class Law>
class PairTable {
public:
    using Law_t = Law;
    using Params = typename Law::PairParams;

    explicit PairTable(const std::vector<Material>& materials) : count_(materials.size()) {
        params_.reserve(count_ * count_);
        for (const Material& a : materials)
            for (const Material& b : materials) params_.push_back(Law::pair(a, b));
    }
    const Params& operator()(MaterialIndex a, MaterialIndex b) const {
        return params_[a * count_ + b];
    }

private:
    std::size_t count_;
    std::vector<Params> params_;
};

enum class LawKind { linear, hertz_mindlin };

using ContactModel = std::variant<PairTable<LinearLaw>, PairTable<HertzMindlinLaw>,
                                  PairTable<HertzMindlinTotalLaw>, PairTable<PlaneHertzLaw>>;

// The linear law has one tangential form (linear_law.hpp), the Hertz-Mindlin law both; in
// the plane (`dimension` 2) Hertz's law is that of discs, the line contact of cylinders
// (plane_hertz_law.hpp), with the incremental spring.
inline ContactModel make_contact_model(LawKind kind, const std::vector<Material>& materials,
                                       TangentialForm form = TangentialForm::incremental,
                                       int dimension = 3) {
    if (kind == LawKind::linear) return PairTable<LinearLaw>(materials);
    if (dimension == 2) return PairTable<PlaneHertzLaw>(materials);
    if (form == TangentialForm::total) return PairTable<HertzMindlinTotalLaw>(materials);
    return PairTable<HertzMindlinLaw>(materials);
}

}  // namespace grainlab::contact
