# AMCO gait–terrain ellipse model (amco fit-ellipses). Areas are informative;
# they are recomputed from cov and confidence on load.
format: amco-ellipses
version: 2
source: datasets/sim_proprio/concrete_amble_s0.csv, datasets/sim_proprio/concrete_amble_s1.csv,
  datasets/sim_proprio/concrete_amble_s2.csv, datasets/sim_proprio/concrete_amble_s3.csv,
  datasets/sim_proprio/concrete_amble_s4.csv, datasets/sim_proprio/concrete_amble_s5.csv,
  datasets/sim_proprio/concrete_amble_s6.csv, datasets/sim_proprio/concrete_amble_s7.csv,
  datasets/sim_proprio/concrete_amble_s8.csv, datasets/sim_proprio/concrete_amble_s9.csv,
  datasets/sim_proprio/concrete_crawl_s0.csv, datasets/sim_proprio/concrete_crawl_s1.csv,
  datasets/sim_proprio/concrete_crawl_s2.csv, datasets/sim_proprio/concrete_crawl_s3.csv,
  datasets/sim_proprio/concrete_crawl_s4.csv, datasets/sim_proprio/concrete_crawl_s5.csv,
  datasets/sim_proprio/concrete_crawl_s6.csv, datasets/sim_proprio/concrete_crawl_s7.csv,
  datasets/sim_proprio/concrete_crawl_s8.csv, datasets/sim_proprio/concrete_crawl_s9.csv,
  datasets/sim_proprio/concrete_trot_s0.csv, datasets/sim_proprio/concrete_trot_s1.csv,
  datasets/sim_proprio/concrete_trot_s2.csv, datasets/sim_proprio/concrete_trot_s3.csv,
  datasets/sim_proprio/concrete_trot_s4.csv, datasets/sim_proprio/concrete_trot_s5.csv,
  datasets/sim_proprio/concrete_trot_s6.csv, datasets/sim_proprio/concrete_trot_s7.csv,
  datasets/sim_proprio/concrete_trot_s8.csv, datasets/sim_proprio/concrete_trot_s9.csv,
  datasets/sim_proprio/grass_amble_s0.csv, datasets/sim_proprio/grass_amble_s1.csv,
  datasets/sim_proprio/grass_amble_s2.csv, datasets/sim_proprio/grass_amble_s3.csv,
  datasets/sim_proprio/grass_amble_s4.csv, datasets/sim_proprio/grass_amble_s5.csv,
  datasets/sim_proprio/grass_amble_s6.csv, datasets/sim_proprio/grass_amble_s7.csv,
  datasets/sim_proprio/grass_amble_s8.csv, datasets/sim_proprio/grass_amble_s9.csv,
  datasets/sim_proprio/grass_crawl_s0.csv, datasets/sim_proprio/grass_crawl_s1.csv,
  datasets/sim_proprio/grass_crawl_s2.csv, datasets/sim_proprio/grass_crawl_s3.csv,
  datasets/sim_proprio/grass_crawl_s4.csv, datasets/sim_proprio/grass_crawl_s5.csv,
  datasets/sim_proprio/grass_crawl_s6.csv, datasets/sim_proprio/grass_crawl_s7.csv,
  datasets/sim_proprio/grass_crawl_s8.csv, datasets/sim_proprio/grass_crawl_s9.csv,
  datasets/sim_proprio/grass_trot_s0.csv, datasets/sim_proprio/grass_trot_s1.csv,
  datasets/sim_proprio/grass_trot_s2.csv, datasets/sim_proprio/grass_trot_s3.csv,
  datasets/sim_proprio/grass_trot_s4.csv, datasets/sim_proprio/grass_trot_s5.csv,
  datasets/sim_proprio/grass_trot_s6.csv, datasets/sim_proprio/grass_trot_s7.csv,
  datasets/sim_proprio/grass_trot_s8.csv, datasets/sim_proprio/grass_trot_s9.csv,
  datasets/sim_proprio/rocks_amble_s0.csv, datasets/sim_proprio/rocks_amble_s1.csv,
  datasets/sim_proprio/rocks_amble_s2.csv, datasets/sim_proprio/rocks_amble_s3.csv,
  datasets/sim_proprio/rocks_amble_s4.csv, datasets/sim_proprio/rocks_amble_s5.csv,
  datasets/sim_proprio/rocks_amble_s6.csv, datasets/sim_proprio/rocks_amble_s7.csv,
  datasets/sim_proprio/rocks_amble_s8.csv, datasets/sim_proprio/rocks_amble_s9.csv,
  datasets/sim_proprio/rocks_crawl_s0.csv, datasets/sim_proprio/rocks_crawl_s1.csv,
  datasets/sim_proprio/rocks_crawl_s2.csv, datasets/sim_proprio/rocks_crawl_s3.csv,
  datasets/sim_proprio/rocks_crawl_s4.csv, datasets/sim_proprio/rocks_crawl_s5.csv,
  datasets/sim_proprio/rocks_crawl_s6.csv, datasets/sim_proprio/rocks_crawl_s7.csv,
  datasets/sim_proprio/rocks_crawl_s8.csv, datasets/sim_proprio/rocks_crawl_s9.csv,
  datasets/sim_proprio/rocks_trot_s0.csv, datasets/sim_proprio/rocks_trot_s1.csv,
  datasets/sim_proprio/rocks_trot_s2.csv, datasets/sim_proprio/rocks_trot_s3.csv,
  datasets/sim_proprio/rocks_trot_s4.csv, datasets/sim_proprio/rocks_trot_s5.csv,
  datasets/sim_proprio/rocks_trot_s6.csv, datasets/sim_proprio/rocks_trot_s7.csv,
  datasets/sim_proprio/rocks_trot_s8.csv, datasets/sim_proprio/rocks_trot_s9.csv,
  datasets/sim_proprio/sand_amble_s0.csv, datasets/sim_proprio/sand_amble_s1.csv,
  datasets/sim_proprio/sand_amble_s2.csv, datasets/sim_proprio/sand_amble_s3.csv,
  datasets/sim_proprio/sand_amble_s4.csv, datasets/sim_proprio/sand_amble_s5.csv,
  datasets/sim_proprio/sand_amble_s6.csv, datasets/sim_proprio/sand_amble_s7.csv,
  datasets/sim_proprio/sand_amble_s8.csv, datasets/sim_proprio/sand_amble_s9.csv,
  datasets/sim_proprio/sand_crawl_s0.csv, datasets/sim_proprio/sand_crawl_s1.csv,
  datasets/sim_proprio/sand_crawl_s2.csv, datasets/sim_proprio/sand_crawl_s3.csv,
  datasets/sim_proprio/sand_crawl_s4.csv, datasets/sim_proprio/sand_crawl_s5.csv,
  datasets/sim_proprio/sand_crawl_s6.csv, datasets/sim_proprio/sand_crawl_s7.csv,
  datasets/sim_proprio/sand_crawl_s8.csv, datasets/sim_proprio/sand_crawl_s9.csv,
  datasets/sim_proprio/sand_trot_s0.csv, datasets/sim_proprio/sand_trot_s1.csv, datasets/sim_proprio/sand_trot_s2.csv,
  datasets/sim_proprio/sand_trot_s3.csv, datasets/sim_proprio/sand_trot_s4.csv, datasets/sim_proprio/sand_trot_s5.csv,
  datasets/sim_proprio/sand_trot_s6.csv, datasets/sim_proprio/sand_trot_s7.csv, datasets/sim_proprio/sand_trot_s8.csv,
  datasets/sim_proprio/sand_trot_s9.csv
signals:
- joint_position.fl.hx
- joint_position.fr.hx
- joint_position.hl.hx
- joint_position.hr.hx
- joint_torque.fl.kn
- joint_torque.fr.kn
- joint_torque.hl.kn
- joint_torque.hr.kn
- battery_current
stats:
- mean
- std
window_s: 4.0
hop_s: 0.5
reference:
  terrain: stable
  gait: trot
confidence: 0.95
ref_mean:
- -0.011908586752443391
- 0.03126949581132076
- 0.015617248004716987
- 0.0029231921319433952
- 3.9176920273396245
- 3.9665641081792438
- 5.104195018396225
- 5.329963750284908
- 4.69350326792453
- 0.007343613074655334
- 0.00662175473133096
- 0.005412563578176761
- 0.004875350608042105
- 4.478041012286644
- 4.552891439463258
- 5.331153005727281
- 5.540384051827521
- 0.9421291830267425
scale:
- 0.03495847758016441
- 0.03604058331466603
- 0.053970065224353915
- 0.05396723689549752
- 0.41255926633224504
- 0.3251676976843643
- 0.7631797446338983
- 0.6844819236474311
- 1.598740110129528
- 0.04485466404896914
- 0.0460514544283577
- 0.04564837984854553
- 0.04622652226229146
- 0.9216391731763172
- 0.9543934961201246
- 1.5411835236449096
- 1.5387440997711426
- 0.8658734114785595
components:
- - 0.01854243072610281
  - -0.026952548658047026
  - 0.2004253192455954
  - -0.19777514958503592
  - -0.058176388235965326
  - -0.012264099485912887
  - 0.2415748682152973
  - 0.2681133337107147
  - 0.31030423931350676
  - -0.29064596674053833
  - -0.2888255122512768
  - -0.2974269282121175
  - -0.29638312032188563
  - 0.25596714636730716
  - 0.26942727582373627
  - 0.30830141192566507
  - 0.31020472248462716
  - 0.12645026111858873
- - 0.4503716551152216
  - -0.4348304131522638
  - -0.33585253302689866
  - 0.3440502236520909
  - -0.02203411144150598
  - 0.09568647648556176
  - 0.16177634626073853
  - 0.16145661636456457
  - -0.07129524325319786
  - -0.1934151067580936
  - -0.20319354153588093
  - -0.16715722291128096
  - -0.16794732589760117
  - -0.08206221284390607
  - -0.0779706025181024
  - -0.10856236428651779
  - -0.12039217032346941
  - -0.36880566624385647
explained_variance_ratio:
- 0.5228381957406641
- 0.20734826070201381
ellipses:
- terrain: stable
  gait: amble
  mean:
  - 1.6234860744657
  - -3.9475185288907504
  cov:
  - - 0.004344607180762747
    - -0.014335600486101493
  - - -0.014335600486101493
    - 0.04889153809213776
  n: 530
  s_mean: 0.20546662966326282
  area: 0.04946151538989675
- terrain: stable
  gait: crawl
  mean:
  - -5.9110624816199895
  - -0.9132778681811474
  cov:
  - - 0.006831355902525594
    - 0.008400794653023309
  - - 0.008400794653023309
    - 0.018971943885087335
  n: 530
  s_mean: 0.14213718832186434
  area: 0.14461788880204873
- terrain: stable
  gait: trot
  mean:
  - -2.6835386638202274e-15
  - 1.6670136183399538e-15
  cov:
  - - 0.001263330838426069
    - 0.0009473609246051706
  - - 0.0009473609246051706
    - 0.0007258593336911326
  n: 530
  s_mean: 0.035703501528262876
  area: 0.0026289756217226356
- terrain: granular
  gait: amble
  mean:
  - -0.33976862009784314
  - 2.3037861900108596
  cov:
  - - 0.00042127109348752775
    - -1.4509833338843614e-05
  - - -1.4509833338843614e-05
    - 0.0022113860980340913
  n: 530
  s_mean: 6.552384894788989
  area: 0.01816548110070083
- terrain: granular
  gait: crawl
  mean:
  - -5.729299088461077
  - -1.357666568719587
  cov:
  - - 0.02835673531862885
    - 0.03277515638845292
  - - 0.03277515638845292
    - 0.06306481603483542
  n: 530
  s_mean: 0.5409316999426109
  area: 0.5029940119015283
- terrain: granular
  gait: trot
  mean:
  - -0.8754932635415947
  - 0.9545453194879718
  cov:
  - - 0.0026957374292526865
    - -0.0005205377162643467
  - - -0.0005205377162643467
    - 0.0001066466394953561
  n: 530
  s_mean: 1.2956226053917927
  area: 0.0024201553798185197
- terrain: poor_foothold
  gait: amble
  mean:
  - 1.9482294935289297
  - -4.281249663594493
  cov:
  - - 0.18930616245361181
    - -0.23727694133806904
  - - -0.23727694133806904
    - 0.45611618557922085
  n: 530
  s_mean: 0.6622465781998722
  area: 3.262652604755178
- terrain: poor_foothold
  gait: crawl
  mean:
  - -5.83977836159318
  - -0.8657394162588357
  cov:
  - - 0.014538851906534948
    - 0.007229729657818484
  - - 0.007229729657818484
    - 0.021483560035862482
  n: 530
  s_mean: 0.1807625725725245
  area: 0.3035526972508261
- terrain: poor_foothold
  gait: trot
  mean:
  - -0.04555883463861791
  - -0.7214486459623342
  cov:
  - - 0.12252110664340243
    - -0.1471987546718385
  - - -0.1471987546718385
    - 0.23678577222296768
  n: 530
  s_mean: 0.7666643127498735
  area: 1.6130310935619894
- terrain: high_resistance
  gait: amble
  mean:
  - 1.4074907069258886
  - 0.9947700242975938
  cov:
  - - 0.01767721586320893
    - -0.02209991814207851
  - - -0.02209991814207851
    - 0.03085003644707895
  n: 530
  s_mean: 4.948700962700682
  area: 0.14202923925108976
- terrain: high_resistance
  gait: crawl
  mean:
  - -5.628510628311163
  - -1.793779457846302
  cov:
  - - 0.0141473659916225
    - 0.0204811997999411
  - - 0.0204811997999411
    - 0.052144286729178695
  n: 530
  s_mean: 0.9410677756805204
  area: 0.3357761558203874
- terrain: high_resistance
  gait: trot
  mean:
  - 0.28920435396722527
  - 1.2133930709723597
  cov:
  - - 0.007276651590309201
    - -0.0005495052403442352
  - - -0.0005495052403442352
    - 5.463783468267233e-05
  n: 530
  s_mean: 1.2502099002561249
  area: 0.005820595296651058
hip_reference:
  signals:
  - joint_position.fl.hx
  - joint_position.fr.hx
  - joint_position.hl.hx
  - joint_position.hr.hx
  min:
  - -0.024645
  - 0.015932
  - 0.0034471
  - -0.0072113
  max:
  - 0.005178
  - 0.05111
  - 0.030333
  - 0.013457
  per_gait:
    trot:
      min:
      - -0.024645
      - 0.015932
      - 0.0034471
      - -0.0072113
      max:
      - 0.005178
      - 0.05111
      - 0.030333
      - 0.013457
    crawl:
      min:
      - -0.19926
      - -0.11438
      - -0.16083
      - -0.16532
      max:
      - 0.15299
      - 0.21988
      - 0.19416
      - 0.1858
    amble:
      min:
      - -0.13333
      - 0.012895
      - 0.092974
      - -0.15268
      max:
      - 0.004386
      - 0.14054
      - 0.17075
      - -0.07476
