// The application icon (resources/icons/armtune.svg, the window's icon through the ui's
// resources and the installed hicolor icon): it loads, and at 48 and 256 pixels shows the arm
// where the drawing puts it.

#include <QApplication>
#include <QIcon>
#include <QImage>
#include <QPixmap>
#include <QTest>

class TestAppIcon : public QObject {
    Q_OBJECT

private slots:
    void drawsTheArm_data();
    void drawsTheArm();
};

void TestAppIcon::drawsTheArm_data() {
    QTest::addColumn<int>("size");
    QTest::newRow("48 px (a launcher)") << 48;
    QTest::newRow("256 px (a software centre)") << 256;
}

void TestAppIcon::drawsTheArm() {
    QFETCH(int, size);
    const QIcon icon(QStringLiteral(":/icons/armtune.svg"));
    QVERIFY(!icon.isNull());
    const QImage image =
        icon.pixmap(QSize(size, size)).toImage().convertToFormat(QImage::Format_ARGB32);
    QCOMPARE(image.size(), QSize(size, size));
    // At a point of the 128-unit drawing, scaled to this size.
    const auto at = [&](double x, double y) {
        return QColor::fromRgba(image.pixel(int(x * size / 128.0), int(y * size / 128.0)));
    };
    const QColor corner = at(0.5, 0.5), background = at(20, 30), payload = at(96, 40),
                 pivot = at(35, 85), rod = at(67, 64);
    QCOMPARE(corner.alpha(), 0); // the rounded square's margin is transparent
    QCOMPARE(background.alpha(), 255);
    QVERIFY2(background.blue() > background.red() + 40, qPrintable(background.name()));
    QVERIFY2(payload.red() > 200 && payload.blue() < 120, qPrintable(payload.name())); // orange
    QVERIFY2(pivot.red() > 200 && pivot.green() > 200 && pivot.blue() > 200,
             qPrintable(pivot.name())); // light
    QVERIFY2(rod.red() > 200 && rod.blue() > 200, qPrintable(rod.name()));
}

QTEST_MAIN(TestAppIcon)
#include "test_app_icon.moc"
