// The evaluator: small designs are evaluated at once; large ones in the background, where a
// storm of changes never builds a backlog and the last input is what is shown in the end.

#include "compare.h"

#include "evaluator.h"
#include "sanitizer.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <memory>

using namespace armtune;
using namespace armtune::ui;

class TestEvaluator : public QObject {
    Q_OBJECT
private slots:
    void smallDesignsAreImmediate();
    void dragStormHasNoBacklog();
    void evaluationsReuseTheirArrays();
    void rejectedInputDropsPendingWork();
    void destroyedWhileEvaluatingAHugeDesign();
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
// Issue 17: the window's evaluation of the largest design (10^6 samples, seconds of work)
// stops on its way when the evaluator is destroyed (the window closing): well within 1 s.
void TestEvaluator::destroyedWhileEvaluatingAHugeDesign() {
    auto p = std::make_unique<Evaluator>();
    DesignInput in = presetInput(Preset::Paper);
    in.period = 0.01;
    in.simulation.duration = 10000.0; // 10^6 samples
    p->setInput(in);
    QVERIFY(p->isBusy());
    QTest::qWait(200); // well into it
    QVERIFY(p->isBusy());
    QElapsedTimer clock;
    clock.start();
    p.reset();
    const qint64 ms = clock.elapsed();
    qInfo("destroyed %lld ms into a 10^6-sample evaluation", static_cast<long long>(ms));
    QVERIFY2(ms < (test::kSanitized ? 10000 : 1000), qPrintable(QString::number(ms)));
}

#include "test_evaluator.moc"
