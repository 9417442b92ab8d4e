<?xml version="1.0" encoding="UTF-8"?>
<genomes version="2">
  <genome version="2" fitness="166.96913088190502" recorded_fitness="249.10777495605322" label="from /work/main/results/paper/stage1/run-08/pool.xml: stage 1 generation 27; fitness: mean of 1 trials on the plain, trial seeds 16590910637888345466">
    <lrf orientation="32" range="212" threshold="31" />
    <horizontal>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <sub>
          <mul>
            <const value="0.28012461003483424" />
            <cos>
              <const value="1.8547841075177847" />
            </cos>
          </mul>
          <sin>
            <const value="0.8589021330268731" />
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="110.78516136724066" recorded_fitness="120.16281017503512" label="from /work/main/results/paper/stage1/run-08/pool.xml: stage 1 generation 31; fitness: mean of 1 trials on the plain, trial seeds 16590910637888345466">
    <lrf orientation="32" range="212" threshold="31" />
    <horizontal>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <sub>
          <mul>
            <const value="0.28012461003483424" />
            <sin>
              <cos>
                <add>
                  <adf />
                  <const value="1.8570932130315354" />
                </add>
              </cos>
            </sin>
          </mul>
          <add>
            <mul>
              <add>
                <add>
                  <pi />
                  <adf />
                </add>
                <sin>
                  <time />
                </sin>
              </add>
              <sin>
                <cos>
                  <const value="1.8547841075177847" />
                </cos>
              </sin>
            </mul>
            <segment_id />
          </add>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="101.94902430621882" recorded_fitness="137.46173194376564" label="from /work/main/results/paper/stage1/run-08/pool.xml: stage 1 generation 26; fitness: mean of 1 trials on the plain, trial seeds 16590910637888345466">
    <lrf orientation="32" range="212" threshold="31" />
    <horizontal>
      <sin>
        <add>
          <time />
          <segment_id />
        </add>
      </sin>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <mul>
          <cos>
            <const value="1.8547841075177847" />
          </cos>
          <div>
            <segment_id />
            <pi />
          </div>
        </mul>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="91.49610355947269" recorded_fitness="111.987998354551" label="from /work/main/results/paper/stage1/run-08/pool.xml: stage 1 generation 35; fitness: mean of 1 trials on the plain, trial seeds 16590910637888345466">
    <lrf orientation="32" range="212" threshold="31" />
    <horizontal>
      <div>
        <pi />
        <mul>
          <add>
            <div>
              <time />
              <const value="0.005642653934880393" />
            </div>
            <sin>
              <const value="0.26988970040025184" />
            </sin>
          </add>
          <div>
            <mul>
              <sub>
                <pi />
                <segment_id />
              </sub>
              <sub>
                <segment_id />
                <segment_id />
              </sub>
            </mul>
            <sin>
              <pi />
            </sin>
          </div>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <sub>
          <mul>
            <const value="0.28012461003483424" />
            <div>
              <mul>
                <time />
                <pi />
              </mul>
              <pi />
            </div>
          </mul>
          <sin>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <const value="1.8547841075177847" />
                  </cos>
                  <add>
                    <sin>
                      <const value="0.8589021330268731" />
                    </sin>
                    <add>
                      <adf />
                      <segment_id />
                    </add>
                  </add>
                </mul>
              </sin>
            </cos>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="91.49610355947269" recorded_fitness="95.64360707051257" label="from /work/main/results/paper/stage1/run-08/pool.xml: stage 1 generation 37; fitness: mean of 1 trials on the plain, trial seeds 16590910637888345466">
    <lrf orientation="32" range="212" threshold="31" />
    <horizontal>
      <div>
        <pi />
        <add>
          <div>
            <time />
            <const value="0.005642653934880393" />
          </div>
          <sin>
            <const value="0.26988970040025184" />
          </sin>
        </add>
      </div>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <sub>
          <mul>
            <const value="0.28012461003483424" />
            <div>
              <mul>
                <time />
                <pi />
              </mul>
              <pi />
            </div>
          </mul>
          <sin>
            <cos>
              <sin>
                <mul>
                  <cos>
                    <const value="1.8547841075177847" />
                  </cos>
                  <add>
                    <sin>
                      <const value="0.8589021330268731" />
                    </sin>
                    <add>
                      <adf />
                      <segment_id />
                    </add>
                  </add>
                </mul>
              </sin>
            </cos>
          </sin>
        </sub>
      </div>
    </vertical>
  </genome>
  <genome version="2" fitness="76.61834375547588" recorded_fitness="116.0027663700408" label="from /work/main/results/paper/stage1/run-08/pool.xml: stage 1 generation 38; fitness: mean of 1 trials on the plain, trial seeds 16590910637888345466">
    <lrf orientation="32" range="212" threshold="31" />
    <horizontal>
      <div>
        <pi />
        <mul>
          <add>
            <div>
              <time />
              <const value="0.005642653934880393" />
            </div>
            <sin>
              <const value="0.26988970040025184" />
            </sin>
          </add>
          <div>
            <time />
            <add>
              <const value="0.7426151952981184" />
              <time />
            </add>
          </div>
        </mul>
      </div>
    </horizontal>
    <vertical>
      <div>
        <adf />
        <sub>
          <mul>
            <const value="0.28012461003483424" />
            <sin>
              <add>
                <adf />
                <sub>
                  <sin>
                    <sub>
                      <cos>
                        <add>
                          <adf />
                          <cos>
                            <const value="1.8547841075177847" />
                          </cos>
                        </add>
                      </cos>
                      <sin>
                        <const value="1.8547841075177847" />
                      </sin>
                    </sub>
                  </sin>
                  <pi />
                </sub>
              </add>
            </sin>
          </mul>
          <add>
            <adf />
            <const value="1.8570932130315354" />
          </add>
        </sub>
      </div>
    </vertical>
  </genome>
</genomes>
