#include "world/people.h"

#include <numbers>

#include "world/hashing.h"

namespace evermap::sim::world {

namespace {

constexpr double kPi = std::numbers::pi;

// Chair poses in the desk frame; the sitter faces -y (local yaw -pi/2).
Pose2 PushedIn() { return {0.0, kDeskHalfDepth + 0.15, -kPi / 2}; }

Pose2 Seated(std::uint64_t h) {
  return {0.08 * Signed(Mix64(h)), kDeskHalfDepth + 0.45 + 0.06 * Signed(Mix64(h + 1)),
          -kPi / 2 + 0.15 * Signed(Mix64(h + 2))};
}

Pose2 LeftOut(std::uint64_t h) {
  return {0.15 * Signed(Mix64(h)), kDeskHalfDepth + 0.4 + 0.3 * Unit(Mix64(h + 1)),
          -kPi / 2 + 0.7 * Signed(Mix64(h + 2))};
}

std::uint32_t Seed32(std::uint64_t h) { return static_cast<std::uint32_t>(h >> 32); }

void AddLaptop(std::vector<Box>& out, const Pose2& desk, std::uint64_t h, std::uint32_t id) {
  const double u = -0.42 + 0.05 * Signed(h), top = kDeskTopZ;
  const double yaw = 0.2 * Signed(Mix64(h));
  const Pose2 f = desk.Compose({u, 0.05, yaw});
  out.push_back(LocalBox(f, {0, 0, top + 0.01}, {0.17, 0.12, 0.01},
                         Mat(Texture::kMetal, 0.7f, 0.7f, 0.72f, Seed32(h)), id));
  out.push_back(LocalBox(f, {0, -0.12, top + 0.13}, {0.17, 0.008, 0.11},
                         Mat(Texture::kScreen, 0.1f, 0.1f, 0.12f, Seed32(h) + 1), id));
}

void AddBag(std::vector<Box>& out, const Pose2& desk, std::uint64_t h, std::uint32_t id) {
  const float r = static_cast<float>(0.15 + 0.5 * Unit(Mix64(h)));
  out.push_back(LocalBox(desk, {0.55, 0.5, 0.17}, {0.16, 0.07, 0.17},
                         Mat(Texture::kFabric, r, 0.2f, 0.6f - 0.5f * r, Seed32(h), 0.02f), id,
                         0.3 * Signed(h)));
}

void AddMug(std::vector<Box>& out, const Pose2& desk, std::uint64_t h, std::uint32_t id) {
  const float g = static_cast<float>(Unit(Mix64(h)));
  out.push_back(LocalBox(desk, {0.25 + 0.06 * Signed(h), 0.2, kDeskTopZ + 0.05}, {0.04, 0.04, 0.05},
                         Mat(Texture::kPlain, 0.9f - 0.6f * g, 0.3f + 0.5f * g, 0.3f, Seed32(h)),
                         id));
}

}  // namespace

Pose2 DeskChairPose(const Layout& layout, const DayPlan& plan, std::uint64_t seed, int k, Ticks t) {
  const Pose2& desk = layout.desks[static_cast<size_t>(k)].frame;
  Pose2 local = PushedIn();
  if (k < static_cast<int>(plan.people.size())) {
    for (const Segment& s : plan.people[static_cast<size_t>(k)].segments) {
      if (s.seat != -1) continue;
      if (t < s.when.begin) break;
      if (t < s.when.end) {
        local = Seated(Hash(seed, Purpose::kChairSeated, {k, s.when.begin}));
        break;
      }
      local = LeftOut(Hash(seed, Purpose::kChairLeft, {k, s.when.end}));
    }
    if (plan.workday && t >= plan.chairs_pushed_in) local = PushedIn();
  }
  return desk.Compose(local);
}

std::vector<ChairMove> DeskChairMoves(const DayPlan& plan, int k) {
  std::vector<ChairMove> moves;
  if (k >= static_cast<int>(plan.people.size())) return moves;
  for (const Segment& s : plan.people[static_cast<size_t>(k)].segments) {
    if (s.seat != -1) continue;
    moves.push_back({s.when.begin, "pulled out"});
    moves.push_back({s.when.end, "left out"});
  }
  if (!moves.empty()) moves.push_back({plan.chairs_pushed_in, "pushed in"});
  return moves;
}

Pose2 MeetingChairPose(const Layout& layout, std::uint64_t seed, int k, std::int64_t day) {
  const std::uint64_t h = Hash(seed, Purpose::kMeetingChair, {k, FloorDiv(day, 7)});
  const Pose2& spot = layout.meeting_seats[static_cast<size_t>(4 + k)];
  return spot.Compose(
      {0.05 * Signed(Mix64(h)), 0.05 * Signed(Mix64(h + 1)), 0.2 * Signed(Mix64(h + 2))});
}

void AddPerson(std::vector<Box>& out, const Pose2& f, std::uint64_t seed, int k, std::uint32_t id) {
  const std::uint64_t h = Hash(seed, Purpose::kAppearance, {k});
  const auto u = [h](int i) {
    return static_cast<float>(Unit(Mix64(h + static_cast<std::uint64_t>(i))));
  };
  const Material trousers = Mat(Texture::kFabric, 0.1f + 0.3f * u(1), 0.1f + 0.2f * u(2),
                                0.15f + 0.3f * u(3), Seed32(h), 0.02f);
  const Material shirt = Mat(Texture::kFabric, 0.2f + 0.7f * u(4), 0.2f + 0.7f * u(5),
                             0.2f + 0.7f * u(6), Seed32(h) + 1, 0.03f);
  const float tone = 0.35f + 0.5f * u(7);
  const Material skin =
      Mat(Texture::kSkin, tone + 0.1f, tone * 0.8f, tone * 0.65f, Seed32(h) + 2, 0.05f);
  const Material hair =
      Mat(Texture::kFabric, 0.1f + 0.4f * u(8), 0.08f + 0.25f * u(8), 0.05f, Seed32(h) + 3, 0.01f);
  const double s = 0.95 + 0.1 * u(9);  // sitting height
  out.push_back(LocalBox(f, {0.14, 0, 0.55}, {0.2, 0.17, 0.07}, trousers, id));
  out.push_back(LocalBox(f, {0.32, 0, 0.26}, {0.06, 0.15, 0.24}, trousers, id));
  out.push_back(LocalBox(f, {-0.06, 0, 0.62 + 0.28 * s}, {0.11, 0.2, 0.28 * s}, shirt, id));
  out.push_back(LocalBox(f, {0.08, 0, 0.84 * s}, {0.16, 0.25, 0.05}, shirt, id));
  out.push_back(LocalBox(f, {0.2, 0, 0.84 * s + 0.06}, {0.05, 0.2, 0.02}, skin, id));
  out.push_back(LocalBox(f, {-0.06, 0, 0.62 + 0.56 * s + 0.14}, {0.09, 0.08, 0.12}, skin, id));
  out.push_back(LocalBox(f, {-0.08, 0, 0.62 + 0.56 * s + 0.27}, {0.1, 0.09, 0.03}, hair, id));
}

void AddPeopleAndChairs(std::vector<Box>& out, const Layout& layout, const DayPlan& plan,
                        std::uint64_t seed, Ticks t) {
  for (size_t k = 0; k < layout.desks.size(); ++k) {
    const DeskSpot& d = layout.desks[k];
    const int ki = static_cast<int>(k);
    AddChair(out, DeskChairPose(layout, plan, seed, ki, t),
             static_cast<std::uint32_t>(Hash(seed, Purpose::kLayout, {-2, ki})), d.chair_id);
    if (k >= plan.people.size()) continue;
    const PersonDay& pd = plan.people[k];
    const int seat = pd.SeatAt(t);
    if (seat == -1) {
      AddPerson(out, DeskChairPose(layout, plan, seed, ki, t), seed, ki, d.person_id);
    } else if (seat >= 0) {
      const Pose2 chair = seat < 4 ? layout.meeting_seats[static_cast<size_t>(seat)]
                                   : MeetingChairPose(layout, seed, seat - 4, plan.day);
      AddPerson(out, chair, seed, ki, d.person_id);
    }
    const std::uint64_t h = Hash(seed, Purpose::kItemPlace, {ki, plan.day});
    if (pd.laptop && pd.laptop->Contains(t)) AddLaptop(out, d.frame, Mix64(h + 1), d.laptop_id);
    if (pd.bag && pd.bag->Contains(t)) AddBag(out, d.frame, Mix64(h + 2), d.bag_id);
    if (pd.mug && pd.mug->Contains(t)) AddMug(out, d.frame, Mix64(h + 3), d.mug_id);
  }
  if (plan.meeting_chairs && plan.meeting_chairs->Contains(t)) {
    for (size_t k = 0; k < layout.meeting_chair_ids.size(); ++k) {
      const int ki = static_cast<int>(k);
      AddChair(out, MeetingChairPose(layout, seed, ki, plan.day),
               static_cast<std::uint32_t>(Hash(seed, Purpose::kLayout, {-3, ki})),
               layout.meeting_chair_ids[k]);
    }
  }
}

}  // namespace evermap::sim::world
