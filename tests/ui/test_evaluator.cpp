// The evaluator: small designs are evaluated at once; large ones in the background, where a
// storm of changes never builds a backlog and the last input is what is shown in the end.

#include "compare.h"

#include "evaluator.h"

#include <QSignalSpy>
#include <QTest>

using namespace armtune;
using namespace armtune::ui;

class TestEvaluator : public QObject {
    Q_OBJECT
private slots:
    void smallDesignsAreImmediate();
    void dragStormHasNoBacklog();
    void evaluationsReuseTheirArrays();
    void rejectedInputDropsPendingWork();
};

void TestEvaluator::smallDesignsAreImmediate() {
    Evaluator p;
    QSignalSpy spy(&p, &Evaluator::evaluated);
    DesignInput in = presetInput(Preset::Paper);
    in.q1 = 5.0;
    p.setInput(in);
    QCOMPARE(spy.count(), 1); // synchronous
    QVERIFY(!p.isBusy());
    QCOMPARE(p.evaluation().input, in);
}

void TestEvaluator::evaluationsReuseTheirArrays() {
    // Two evaluations alternate: the third is computed into the first one's arrays.
    Evaluator p;
    DesignInput in = presetInput(Preset::Paper);
    in.q1 = 5.0;
    p.setInput(in);
    const double* first = p.evaluation()
                              .responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)]
                              .result.value->fineAngle.data();
    in.q1 = 6.0;
    p.setInput(in);
    in.q1 = 7.0;
    p.setInput(in);
    QCOMPARE(p.evaluation()
                 .responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)]
                 .result.value->fineAngle.data(),
             first);
    // And the values are those of a fresh evaluation.
    const Evaluation fresh = evaluate(in);
    QCOMPARE(p.evaluation()
                 .responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)]
                 .result.value->fineAngle,
             fresh.responses[Evaluation::index(Controller::Deadbeat, Plant::Nonlinear)]
                 .result.value->fineAngle);
    QCOMPARE(p.evaluation().design.lqr.value->K, fresh.design.lqr.value->K);
}

void TestEvaluator::dragStormHasNoBacklog() {
    Evaluator p;
    QSignalSpy spy(&p, &Evaluator::evaluated);
    DesignInput in = presetInput(Preset::Paper);
    in.simulation.duration = 2000.0; // 20000 samples x 10 substeps: in the background
    const int before = p.evaluationCount();
    for (int i = 0; i < 1000; ++i) {
        in.q1 = 1.0 + 0.01 * i;
        p.setInput(in);
    }
    QVERIFY(p.isBusy());
    QCOMPARE(p.input(), in);
    while (p.isBusy()) {
        QVERIFY(spy.wait(120000)); // waits for the signal, not for a time
    }
    // The first change and the last one ran; the 998 between were dropped.
    QCOMPARE(p.evaluationCount() - before, 2);
    QCOMPARE(p.evaluation().input, in);
    QCOMPARE(spy.count(), 1); // the stale first result was never shown
    ARMTUNE_COMPARE_ABS(p.evaluation().input.q1, 1.0 + 0.01 * 999, 0.0);
}

void TestEvaluator::rejectedInputDropsPendingWork() {
    Evaluator p;
    DesignInput big = presetInput(Preset::Paper);
    big.simulation.duration = 2000.0;
    p.setInput(big);
    QVERIFY(p.isBusy());
    DesignInput bad = big;
    bad.r = -1.0;
    QSignalSpy rejected(&p, &Evaluator::rejected);
    QSignalSpy busy(&p, &Evaluator::busyChanged);
    p.setInput(bad);
    QCOMPARE(rejected.count(), 1);
    while (p.isBusy()) {
        QVERIFY(busy.wait(120000));
    }
    // The background result belonged to an input that is no longer current: not shown.
    QCOMPARE(p.evaluation().input, presetInput(Preset::Paper));
}

QTEST_MAIN(TestEvaluator)
#include "test_evaluator.moc"
