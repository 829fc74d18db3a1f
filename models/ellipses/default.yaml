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
- 0.03516122372962497
- 0.03637236800431031
- 0.053284858845099516
- 0.0527199622021837
- 0.47630014477926474
- 0.43827048042554356
- 0.739081843362536
- 0.6478157069983628
- 1.479129419139123
- 0.06021933667525188
- 0.061279135760724066
- 0.05902133408634743
- 0.059634473978779995
- 0.8732453668196113
- 0.9034891276825245
- 1.3770722992361262
- 1.3755651498444854
- 0.8286273650579942
components:
- - -0.0270342963954597
  - 0.02831039372443178
  - -0.17849357158970597
  - 0.1663876040215616
  - -0.16381920310272954
  - -0.21458466828717143
  - -0.2133893024160018
  - -0.24571070386049265
  - -0.2902253857387136
  - 0.29719213133074024
  - 0.29539349073058624
  - 0.30045520689115884
  - 0.2999023555011983
  - -0.2580721736308463
  - -0.2697989273830978
  - -0.2853050113107252
  - -0.29208369282569946
  - -0.11832276152013183
- - 0.43388428736374085
  - -0.4206080347979638
  - -0.36165831332122733
  - 0.3732862717530925
  - 0.10111202801184149
  - 0.17224151261832962
  - 0.10951654733257309
  - 0.11788044507297411
  - -0.10415932756886886
  - -0.16809260990098304
  - -0.17500135308942188
  - -0.14726073061152586
  - -0.14841884248026088
  - -0.05482658360974711
  - -0.05505776273522198
  - -0.15657258654036088
  - -0.1602131897083504
  - -0.35951256293897177
explained_variance_ratio:
- 0.5461381060413418
- 0.21400933798924587
ellipses:
- terrain: stable
  gait: amble
  mean:
  - -1.2237452646900753
  - -4.304158061786249
  cov:
  - - 0.00584992807898674
    - 0.016928252094952315
  - - 0.016928252094952315
    - 0.05058353823662538
  n: 530
  s_mean: 0.21264315880376045
  area: 0.0575383258672784
- terrain: stable
  gait: crawl
  mean:
  - 6.357010721297722
  - -1.6335826067007584
  cov:
  - - 0.029490194368389278
    - -0.0072826168871639825
  - - -0.0072826168871639825
    - 0.031347774100811826
  n: 530
  s_mean: 0.22567570003133355
  area: 0.5556425458168616
- terrain: stable
  gait: trot
  mean:
  - 2.9000125152431596e-15
  - 1.5548784744022833e-15
  cov:
  - - 0.0005462183594115297
    - -0.0004178273360651481
  - - -0.0004178273360651481
    - 0.00033243927805308736
  n: 530
  s_mean: 0.02371549669089864
  area: 0.0015753582068072417
- terrain: granular
  gait: amble
  mean:
  - 1.0695210137037154
  - 1.8249576015750189
  cov:
  - - 0.0003078206743653922
    - -7.955842906020292e-05
  - - -7.955842906020292e-05
    - 0.0022503426035532133
  n: 530
  s_mean: 6.544136379187688
  area: 0.015594188627045145
- terrain: granular
  gait: crawl
  mean:
  - 6.3330691765051625
  - -1.1112269657071685
  cov:
  - - 0.022884404560205376
    - -0.009046456741028011
  - - -0.009046456741028011
    - 0.0282270383990711
  n: 530
  s_mean: 0.5477085634756114
  area: 0.44706311619791433
- terrain: granular
  gait: trot
  mean:
  - 0.8544992401379973
  - 0.9956028117534835
  cov:
  - - 0.001637339094021818
    - 0.001005785018677667
  - - 0.001005785018677667
    - 0.0006229774784096521
  n: 530
  s_mean: 1.312099859784889
  area: 0.0017273776481134381
- terrain: poor_foothold
  gait: amble
  mean:
  - -1.3130796631613528
  - -4.789046705080354
  cov:
  - - 0.20088832056104933
    - 0.2725006862446677
  - - 0.2725006862446677
    - 0.4751997926010884
  n: 530
  s_mean: 0.6807435121368903
  area: 2.7409856325872037
- terrain: poor_foothold
  gait: crawl
  mean:
  - 6.396585759859948
  - -1.6497595885888718
  cov:
  - - 0.03770492640010803
    - -0.009752099709528686
  - - -0.009752099709528686
    - 0.031014105597848098
  n: 530
  s_mean: 0.23470457799087377
  area: 0.6169384502851553
- terrain: poor_foothold
  gait: trot
  mean:
  - -0.02202314417398544
  - -0.7036392228923978
  cov:
  - - 0.10816669190715787
    - 0.15979054769397374
  - - 0.15979054769397374
    - 0.2695168299608968
  n: 530
  s_mean: 0.7383085667750461
  area: 1.132454187078059
- terrain: high_resistance
  gait: amble
  mean:
  - -0.34799558963848987
  - 0.16056211924228372
  cov:
  - - 0.01174163164021631
    - 0.01945032973457761
  - - 0.01945032973457761
    - 0.038631382206694986
  n: 530
  s_mean: 4.5504172474306435
  area: 0.16331386422602112
- terrain: high_resistance
  gait: crawl
  mean:
  - 6.323304913646806
  - -1.651453874557663
  cov:
  - - 0.02485933390416535
    - -0.015921682497126846
  - - -0.015921682497126846
    - 0.016167543682963147
  n: 530
  s_mean: 0.1837135733742191
  area: 0.22930888206698055
- terrain: high_resistance
  gait: trot
  mean:
  - -0.1435883134133332
  - 1.0869428241511048
  cov:
  - - 0.005715331417370996
    - 0.001733227905918296
  - - 0.001733227905918296
    - 0.0005373891295881937
  n: 530
  s_mean: 1.0991663599338042
  area: 0.004882243194608706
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
      - -0.22113
      - -0.1862
      - -0.19533
      - -0.20379
      max:
      - 0.20823
      - 0.2411
      - 0.21448
      - 0.20217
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
