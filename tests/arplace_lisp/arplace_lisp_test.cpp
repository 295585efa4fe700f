// The Lisp face of ARPLACE: maps for perceived objects, their best pose, samples and lookups,
// merging, the location resolver (its priority over FIXED, the strategy switch, joint places,
// least commitment) and clear errors.
#include <gtest/gtest.h>

#include "circle_models.hpp"

namespace arplan::testing {
namespace {

class ArplaceLisp : public ::testing::Test {
 protected:
  CircleModels models;
  std::unique_ptr<Interpreter> lisp = arplace_interpreter(models);

  std::string eval(const std::string& code) { return lisp->print(lisp->eval(code)); }
  double number(const std::string& code) { return lisp->to_real(lisp->eval(code)); }
  std::string error_of(const std::string& code) {
    try {
      lisp->eval(code);
    } catch (const Error& e) {
      return e.message();
    }
    return "(no error)";
  }
  // The distance from pose (x y ...) printed by `code` to a point.
  double distance(const std::string& code, double x, double y) {
    return number("(let ((p " + code + ")) (sqrt (+ (expt (- (first p) " + std::to_string(x) +
                  ") 2) (expt (- (second p) " + std::to_string(y) + ") 2))))");
  }
};

// Cup 1 at (-0.2, 0.1): the left arm's circle is centred at (-0.05, -0.45), the right's at
// (-0.35, -0.45), both 0.3 m in radius.
TEST_F(ArplaceLisp, MapForAPerceivedObject) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar m (arplace ?cup :arm :left))");
  EXPECT_EQ(eval("(arplace-p m)"), "t");
  EXPECT_EQ(eval("(arplace-arm m)"), ":left");
  EXPECT_DOUBLE_EQ(number("(arplace-probability m -0.05 -0.45)"), 1.0);
  EXPECT_DOUBLE_EQ(number("(arplace-probability m -0.35 -0.45)"), 0.0);
  EXPECT_DOUBLE_EQ(number("(nth-value 1 (arplace-best m))"), 1.0);
  EXPECT_LE(distance("(arplace-best m)", -0.05, -0.45), 0.3);
  EXPECT_NEAR(number("(third (arplace-best m))"), M_PI / 2, 1e-9);  // facing the table
  EXPECT_DOUBLE_EQ(number("(arplace-probability (arplace ?cup :arm :right) -0.35 -0.45)"), 1.0);
}

TEST_F(ArplaceLisp, SamplesAreWhereTheMapIsAndRepeatable) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar m (arplace ?cup :arm :left))");
  for (int i = 0; i < 20; ++i) EXPECT_LE(distance("(arplace-sample m)", -0.05, -0.45), 0.32);
  EXPECT_EQ(eval("(arplace-sample (arplace ?cup :arm :left))"),
            eval("(arplace-sample (arplace ?cup :arm :left))"));
}

TEST_F(ArplaceLisp, NoArmTakesTheBetterOne) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1 '(0.01 0.0 0.01)))");
  EXPECT_EQ(eval("(arplace-arm (arplace ?cup))"), ":left");  // equal maps: the left arm
  // A left arm that reaches only within 5 cm of its place loses to the right one.
  lisp->eval("(setf (getf *arplace-models* :left) \"" + models.file("small-left.gsm.json") + "\")");
  EXPECT_EQ(eval("(arplace-arm (arplace ?cup))"), ":right");
  EXPECT_EQ(eval("(arplace-arm (arplace ?cup :arm nil))"), ":right");
  EXPECT_EQ(eval("(arplace-arm (arplace ?cup :arm :left))"), ":left");
}

TEST_F(ArplaceLisp, CovarianceSpreadsTheMap) {
  lisp->eval("(defvar sure (arplace (perceived 'cup-1 -0.2 0.1) :arm :left))");
  lisp->eval("(defvar unsure (arplace (perceived 'cup-1 -0.2 0.1 '(0.01 0.0 0.01)) :arm :left))");
  EXPECT_LT(number("(arplace-probability unsure 0.2 -0.45)"), 1.0);
  EXPECT_GT(number("(arplace-probability unsure 0.3 -0.45)"),
            number("(arplace-probability sure 0.3 -0.45)"));
}

TEST_F(ArplaceLisp, MergeIsTheProduct) {
  lisp->eval("(defvar a (arplace (perceived 'cup-1 -0.2 0.1) :arm :left))");
  lisp->eval("(defvar b (arplace (perceived 'cup-2 0.2 0.1) :arm :right))");
  lisp->eval("(defvar ab (arplace-merge a b))");
  EXPECT_DOUBLE_EQ(number("(arplace-probability ab 0.0 -0.45)"), 1.0);
  EXPECT_DOUBLE_EQ(number("(arplace-probability ab -0.3 -0.45)"), 0.0);  // only a's
  EXPECT_EQ(eval("(arplace-arm ab)"), "nil");
  EXPECT_LE(distance("(arplace-best ab)", 0.0, -0.45), 0.3);
}

TEST_F(ArplaceLisp, JointPlaceAssignsArms) {
  lisp->eval("(defvar ?c1 (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar ?c2 (perceived 'cup-2 0.2 0.1))");
  EXPECT_EQ(eval("(nth-value 1 (arplace-joint ?c1 ?c2))"), "(:left :right)");
  EXPECT_EQ(eval("(nth-value 1 (arplace-joint ?c2 ?c1))"), "(:right :left)");
  EXPECT_DOUBLE_EQ(number("(nth-value 1 (arplace-best (arplace-joint ?c1 ?c2)))"), 1.0);
  // A metre apart no place reaches both.
  lisp->eval("(defvar far (perceived 'cup-3 0.6 0.1))");
  lisp->eval("(defvar near (perceived 'cup-4 -0.4 0.1))");
  EXPECT_DOUBLE_EQ(number("(nth-value 1 (arplace-best (arplace-joint near far)))"), 0.0);
}

TEST_F(ArplaceLisp, ResolverGivesTheBestPoseThenSamples) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar loc (a location (to reach) (object ?cup) (arm :left)))");
  EXPECT_EQ(eval("(reference loc)"), eval("(arplace-best (arplace ?cup :arm :left))"));
  EXPECT_EQ(eval("(designator-solution-source loc)"), "arplace");
  EXPECT_EQ(eval("(mapcar #'second (location-arms loc))"), "(:left)");
  EXPECT_DOUBLE_EQ(number("(location-probability loc)"), 1.0);
  lisp->eval("(defvar next (next-solution loc))");
  EXPECT_LE(distance("(reference next)", -0.05, -0.45), 0.32);
  EXPECT_EQ(eval("(mapcar #'second (location-arms next))"), "(:left)");
  // Without an arm: the better arm's map.
  EXPECT_EQ(eval("(reference (a location (to reach) (object ?cup)))"), eval("(reference loc)"));
}

TEST_F(ArplaceLisp, AfterTheSamplesComesFixed) {
  lisp->eval("(setq *arplace-solution-samples* 2)");
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar loc (a location (to reach) (object ?cup) (arm :left)))");
  EXPECT_EQ(
      eval("(designator-solution-source (next-solution (next-solution (next-solution loc))))"),
      "well-in-reach");
}

TEST_F(ArplaceLisp, FixedStrategyAndNoTablesUseWellInReach) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(setq *location-strategy* :fixed)");
  EXPECT_EQ(eval("(designator-solution-source (let ((l (a location (to reach) (object ?cup) (arm "
                 ":left)))) (reference l) l))"),
            "well-in-reach");
  EXPECT_EQ(eval("(reference (a location (to reach) (object ?cup) (arm :left)))"),
            eval("(well-in-reach-pose '(-0.2 0.1 0.77) :left)"));
  lisp->eval("(setq *location-strategy* :arplace *supporting-planes* nil)");
  EXPECT_EQ(eval("(reference (a location (to reach) (object ?cup) (arm :left)))"),
            eval("(well-in-reach-pose '(-0.2 0.1 0.77) :left)"));
}

TEST_F(ArplaceLisp, JointLocationCarriesTheArms) {
  lisp->eval("(defvar ?c1 (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar ?c2 (perceived 'cup-2 0.2 0.1))");
  lisp->eval("(defvar loc (a location (to reach) (object ?c1) (object ?c2)))");
  EXPECT_LE(distance("(reference loc)", 0.0, -0.45), 0.3);
  EXPECT_EQ(eval("(mapcar (lambda (e) (list (desig-prop-value (first e) 'name) (second e))) "
                 "(location-arms loc))"),
            "((cup-1 :left) (cup-2 :right))");
  lisp->eval(
      "(defvar apart (a location (to reach) (object (perceived 'a -0.4 0.1)) "
      "(object (perceived 'b 0.6 0.1))))");
  // No joint place: ARPLACE gives no solution and FIXED answers for the first object.
  EXPECT_EQ(eval("(progn (reference apart) (designator-solution-source apart))"), "well-in-reach");
}

TEST_F(ArplaceLisp, ReconsiderMovesOnlyWhenTheNewBeliefSaysSo) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar loc (a location (to reach) (object ?cup) (arm :left)))");
  lisp->eval("(defvar here (reference loc))");
  EXPECT_EQ(eval("(reconsider-location loc here)"), "nil");  // the same belief: stay
  // A closer look finds the cup 30 cm further right: the place reached is now out of reach.
  lisp->eval(
      "(make-effective-designator ?cup :data '(:name cup-1 :position (0.1 0.1 0.77) "
      ":covariance (0.0 0.0 0.0)))");
  lisp->eval("(defvar better (reconsider-location loc here))");
  EXPECT_EQ(eval("(desig-equal better loc)"), "t");
  EXPECT_LE(distance("(reference better)", 0.25, -0.45), 0.3);
  EXPECT_EQ(eval("(reconsider-location loc (list 0.25 -0.45 1.57))"), "nil");
  // FIXED commits to its first answer.
  lisp->eval("(setq *location-strategy* :fixed)");
  lisp->eval("(defvar fixed (a location (to reach) (object ?cup) (arm :left)))");
  lisp->eval("(reference fixed)");
  EXPECT_EQ(eval("(reconsider-location fixed '(5.0 5.0 0.0))"), "nil");
}

TEST_F(ArplaceLisp, RobotPoseCovarianceBlursTheMap) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  const double sharp = number("(arplace-probability (arplace ?cup :arm :left) 0.2 -0.45)");
  lisp->eval("(setf (value *robot-pose-covariance*) '(0.01 0.0 0.01))");
  const double blurred = number("(arplace-probability (arplace ?cup :arm :left) 0.2 -0.45)");
  EXPECT_EQ(sharp, 1.0);
  EXPECT_LT(blurred, 1.0);
}

TEST_F(ArplaceLisp, BadArgumentsAreClearErrors) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  EXPECT_NE(error_of("(arplace 5)").find("arplace: 5 is not an object designator"),
            std::string::npos);
  EXPECT_NE(error_of("(arplace ?cup :arm :middle)").find("the arm :middle is not :left, :right"),
            std::string::npos);
  EXPECT_NE(
      error_of("(arplace (make-designator 'object '((name cup-9))))").find("not been perceived"),
      std::string::npos);
  EXPECT_NE(
      error_of("(arplace (perceived 'c 0.0 0.1 '(0.01 0.02 0.01)))").find("positive semi-definite"),
      std::string::npos);
  EXPECT_NE(error_of("(arplace (perceived 'c 2.5 2.0))").find("on none of the 1 known table(s)"),
            std::string::npos);
  EXPECT_NE(error_of("(arplace-best 3)").find("arplace-best: 3 is not an ARPLACE map"),
            std::string::npos);
  EXPECT_NE(error_of("(arplace-probability (arplace ?cup) 'x 0)").find("is not a coordinate x"),
            std::string::npos);
  EXPECT_NE(error_of("(let ((*arplace-samples* 0)) (arplace ?cup))").find("number of samples"),
            std::string::npos);
  EXPECT_NE(error_of("(let ((*arplace-models* '(:left \"/nonexistent.gsm\"))) (arplace ?cup))")
                .find("/nonexistent.gsm: no such GSM file"),
            std::string::npos);
  EXPECT_NE(error_of("(let ((*arplace-models* (list :right (getf *arplace-models* :left)))) "
                     "(arplace ?cup :arm :right))")
                .find("is a GSM for the left arm, given for the right arm"),
            std::string::npos);
  EXPECT_NE(error_of("(arplace-sample (arplace-merge (arplace (perceived 'a -0.4 0.1) :arm :left) "
                     "(arplace (perceived 'b 0.6 0.1) :arm :right)))")
                .find("arplace-sample"),
            std::string::npos);
  // In a resolver the cause becomes a designator-error, a plan failure naming the designator.
  EXPECT_NE(
      error_of(
          "(let ((?c (perceived 'c 2.5 2.0))) (reference (a location (to reach) (object ?c))))")
          .find("cannot resolve #<designator"),
      std::string::npos);
}

// A map's grid lives outside the collector's heap. Uncounted, the maps a long run makes pile up
// between collections: each projection of pick-two-cups left about 250 KB of them, which the
// collector found only every 150 runs or so (bench/soak/). Counted, the heap's allocation since
// the last collection grows by the grid's floats.
TEST_F(ArplaceLisp, AMapsGridCountsTowardsTheNextCollection) {
  lisp->eval("(defvar ?cup (perceived 'cup-1 -0.2 0.1))");
  lisp->eval("(defvar m (arplace ?cup :arm :left))");
  const size_t before = lisp->runtime().heap().allocated_bytes();
  lisp->eval("(setq m (arplace ?cup :arm :left))");
  const size_t grew = lisp->runtime().heap().allocated_bytes() - before;
  // This map's grid holds about 14,600 floats; uncounted, the call added under 1 KB.
  EXPECT_GE(grew, 14000 * sizeof(float));
}

}  // namespace
}  // namespace arplan::testing
